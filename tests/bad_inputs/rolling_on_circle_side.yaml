frames:
  - name: W
    joint: {type: rolling_on_circle, radius: 0.3, circle_radius: 1.2, side: above}
