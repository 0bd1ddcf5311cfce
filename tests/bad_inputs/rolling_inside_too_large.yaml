frames:
  - name: W
    joint: {type: rolling_on_circle, radius: 1.5, circle_radius: 1.2, side: inside, motion: t}
