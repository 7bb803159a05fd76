# One cylinder (D = 20 mm = 10 dl, 69 solid particles, METHOD §13.2) in a tank 0.12 m x 0.12 m
# with water 0.08 m deep, dl = 2 mm. Its density and starting centre come from Allrun.
startTime: 0
spacing: 2.0e-3
domain: { min: [-0.008, -0.008], max: [0.128, 0.2] }
generators:
  water:
    type: fluidBlock
    fluidBlock: { min: [0, 0], max: [0.12, 0.08] }
  tank:
    type: tank
    tank: { min: [0, 0], max: [0.12, 0.12], walls: [floor, left, right] }
  cylinder:
    type: disc
    disc: { centre: [0.06, @YC@], diameter: 0.02 }
  solid:
    type: bodyParticles
