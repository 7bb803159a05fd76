# 'fluidBlok' misspelt
startTime: 0
spacing: 1.0e-3
domain: { min: [0, 0], max: [0.1, 0.1] }
generators:
  water:
    type: fluidBlok
