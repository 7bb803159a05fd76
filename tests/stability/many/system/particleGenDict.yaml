# Stability case (tests/stability): 18 layers of alternately 12 and 11 cylinders (D = @D@ m,
# 207 bodies) resting on the floor of a tank 0.12 m wide, in water 0.18 m deep, dl = @DL@ m.
startTime: 0
spacing: @DL@
domain: { min: [-0.02, -0.02], max: [0.14, 0.26] }
generators:
  water:
    type: fluidBlock
    fluidBlock: { min: [0, 0], max: [0.12, 0.18] }
  tank:
    type: tank
    tank: { min: [0, 0], max: [0.12, 0.22], walls: [floor, left, right] }
  stack:
    type: cylinderLayers
    cylinderLayers: { layers: 18, firstRow: 12, diameter: @D@, material: 0, origin: [0, 0] }
  solid:
    type: bodyParticles
