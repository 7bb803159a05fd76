# A block of water 0.02 m x 0.02 m, dl = 4 mm, with nothing below it.
startTime: 0
spacing: 4.0e-3
domain: { min: [-0.016, -0.016], max: [0.036, 0.036] }
generators:
  water:
    type: fluidBlock
    fluidBlock: { min: [0, 0], max: [0.02, 0.02] }
