# A quadrotor without inputs (there is no built-in controller: the law is written in the scene).
frames:
  - name: body
    joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, pitch, roll]}
quadrotors:
  - frame: body
    mass: 0.5
