frames:
  - name: car
    joint: {type: ackermann, wheel_radius: 0.3, wheelbase: 2.6, track: 0, speed: 1, steering: 0.3}
