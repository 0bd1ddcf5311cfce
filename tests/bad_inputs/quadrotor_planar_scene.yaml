# A quadrotor in a planar scene (show.planar defaults to true): gravity would be along -y.
frames:
  - name: body
    joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, pitch, roll]}
quadrotors:
  - frame: body
    mass: 0.5
    thrust: "mass*gravity"
    torque: [0, 0, 0]
