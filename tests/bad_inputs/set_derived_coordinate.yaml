frames:
  - name: robot
    joint: {type: diff_drive, wheel_radius: 0.1, track: 0.5, left: 1, right: 2}
