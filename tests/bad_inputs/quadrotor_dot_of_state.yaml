# dot() differentiates an expression of t only: a let that reads the state cannot be its argument.
frames:
  - name: body
    joint: {type: free, sequence: zyx, coordinates: [x, y, z, yaw, pitch, roll]}
quadrotors:
  - frame: body
    let:
      ez: "z - 1"
      rate: "dot(ez)"
    thrust: "mass*(gravity - 4*ez - 4*rate)"
