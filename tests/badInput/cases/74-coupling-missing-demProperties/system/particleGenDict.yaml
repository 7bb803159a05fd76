# A tank 0.06 m x 0.08 m with water 0.04 m deep and a cylinder (D = 16 mm), dl = 4 mm.
startTime: 0
spacing: 4.0e-3
domain: { min: [-0.016, -0.016], max: [0.076, 0.12] }
generators:
  water:
    type: fluidBlock
    fluidBlock: { min: [0, 0], max: [0.06, 0.04] }
  tank:
    type: tank
    tank: { min: [0, 0], max: [0.06, 0.08], walls: [floor, left, right] }
  cylinder:
    type: disc
    disc: { centre: [0.03, 0.04], diameter: 0.016 }
  solid:
    type: bodyParticles
