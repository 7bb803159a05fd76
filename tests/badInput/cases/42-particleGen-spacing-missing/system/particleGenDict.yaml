# broken: a fluidBlock makes particles, but the top-level 'spacing' is missing
domain: { min: [0, 0], max: [0.26, 0.26] }
generators:
  water:
    type: fluidBlock
    fluidBlock: { min: [0, 0], max: [0.06, 0.12] }
