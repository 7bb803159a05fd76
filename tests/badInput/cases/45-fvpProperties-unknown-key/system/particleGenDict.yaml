# A tank 0.04 m x 0.06 m with water 0.04 m deep, dl = 4 mm.
startTime: 0
spacing: 4.0e-3
domain: { min: [-0.016, -0.016], max: [0.056, 0.08] }
generators:
  water:
    type: fluidBlock
    fluidBlock: { min: [0, 0], max: [0.04, 0.04] }
  tank:
    type: tank
    tank: { min: [0, 0], max: [0.04, 0.06], walls: [floor, left, right] }
