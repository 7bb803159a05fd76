# Hydrostatic tank (METHOD §13.3): water 0.06 m wide and 0.12 m deep at rest in a tank of
# 1 wall + 2 dummy layers, dl = 1 mm.
startTime: 0
spacing: 1.0e-3
domain: { min: [-0.008, -0.008], max: [0.068, 0.2] }   # holds 3 layers up to dl = 2 mm
generators:
  water:
    type: fluidBlock
    fluidBlock: { min: [0, 0], max: [0.06, 0.12] }
  tank:
    type: tank
    tank: { min: [0, 0], max: [0.06, 0.15], walls: [floor, left, right] }
