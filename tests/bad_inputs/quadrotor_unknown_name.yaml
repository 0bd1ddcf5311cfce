# A quadrotor torque reading a body rate that does not exist (omega_w for omega_x).
frames:
  - name: body
    joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, pitch, roll]}
quadrotors:
  - frame: body
    thrust: "mass*gravity"
    torque: ["-0.01*omega_w", "0", "0"]
