# Benchmark: the paper's water column 0.06 m x 0.12 m in its 0.26 m x 0.26 m tank, no plate.
startTime: 0
spacing: @DL@
domain: { min: [-0.02, -0.02], max: [0.28, 0.6] }
generators:
  water: { type: fluidBlock, fluidBlock: { min: [0, 0], max: [0.06, 0.12] } }
  tank: { type: tank, tank: { min: [0, 0], max: [0.26, 0.26] } }
