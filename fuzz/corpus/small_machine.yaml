machine:
  name: a
  bodies: [{name: b, parent: world, joint: {type: revolute, axis: [0, 0, 1]}}]
  actuators: []
trajectory: {type: spiral, centre_m: [1, 0, 0], radius_start_m: 0, radius_end_m: 1}
