# A quadrotor with the removed built-in controller's key: the law is now written in the scene.
frames:
  - name: body
    joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, pitch, roll]}
quadrotors:
  - frame: body
    control:
      position: ["0", "0", "1"]
