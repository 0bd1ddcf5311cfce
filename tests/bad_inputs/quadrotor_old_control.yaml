# A quadrotor with a `control` key, which kinviz does not know: a scene writes the law as inputs.
frames:
  - name: body
    joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, pitch, roll]}
quadrotors:
  - frame: body
    control:
      position: ["0", "0", "1"]
