# Two discs D = 1 cm, 0.1 mm apart, approaching each other at 0.5 m/s each (relative 1 m/s).
startTime: 0
domain: { min: [-0.05, -0.05], max: [0.05, 0.05] }
generators:
  left:
    type: disc
    disc: { centre: [-0.00505, 0], diameter: 0.01, velocity: [0.5, 0] }
  right:
    type: disc
    disc: { centre: [0.00505, 0], diameter: 0.01, velocity: [-0.5, 0] }
