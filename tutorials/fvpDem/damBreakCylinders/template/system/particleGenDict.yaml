# Water dam break with cylinder layers (Zhang et al. 2009, §3.2; METHOD §13.1-13.2): the tank
# 0.26 m x 0.26 m, water 0.06 m wide and 0.12 m high held by the plate at x = 0.06 m, and @LAYERS@
# layers of alternately 6 and 5 aluminium cylinders (D = 1 cm) in it, the bottom row of 6 on the
# floor between the left wall and the plate. dl = @DL@ m (the paper: 1 mm, 69 particles per
# cylinder). The cylinders settle from t = -1 s; the plate is pulled up at 2 m/s from t = 0.
startTime: -1
spacing: @DL@
# Fluid leaving the domain is removed and counted in the log (leavingDomain, docs/userGuide.md);
# the domain reaches above and beside the open tank so that the splash stays in the simulation
# (tutorials/fvp/damBreakPlate/README.md).
domain: { min: [-0.1, -0.1], max: [0.36, 0.5] }
generators:
  water:
    type: fluidBlock
    fluidBlock: { min: [0, 0], max: [0.06, 0.12] }
  tank:
    type: tank
    tank: { min: [0, 0], max: [0.26, 0.26], walls: [floor, left, right] }
  plate:
    type: plate
    plate: { x: 0.06, bottom: 0, top: 0.14, side: right }
  stack:
    type: cylinderLayers
    cylinderLayers: { layers: @LAYERS@, firstRow: 6, diameter: 0.01, material: 0, origin: [0, 0] }
  solid:
    type: bodyParticles
    bodyParticles: { clearance: 0.75 }
perturbation: { amplitude: 0, seed: 0 }
