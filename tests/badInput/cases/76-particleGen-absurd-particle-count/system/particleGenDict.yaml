# a 1 m x 1 m block at dl = 10 nm: 1e16 particles
startTime: 0
spacing: 1.0e-8
domain: { min: [-0.1, -0.1], max: [1.1, 1.1] }
generators:
  water:
    type: fluidBlock
    fluidBlock: { min: [0, 0], max: [1, 1] }
