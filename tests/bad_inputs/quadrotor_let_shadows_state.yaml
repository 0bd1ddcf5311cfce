# A let name that is already the quadrotor's pitch angle.
frames:
  - name: body
    joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, pitch, roll]}
quadrotors:
  - frame: body
    let: {pitch: "0.1"}
    thrust: "mass*gravity"
