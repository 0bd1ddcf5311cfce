# A quadrotor thrust whose expression ends in the middle of a sum.
frames:
  - name: body
    joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, pitch, roll]}
quadrotors:
  - frame: body
    thrust: "mass*(gravity - 2*(z - 1) +"
