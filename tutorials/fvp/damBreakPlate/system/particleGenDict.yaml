# The paper's tank without cylinders (Zhang et al. 2009, §3.1; METHOD §13.1): a tank 0.26 m x
# 0.26 m (open top), water 0.06 m wide and 0.12 m high held by a plate at x = 0.06 m, dl = 1 mm.
# Walls: 1 wall + 2 dummy layers (METHOD §5.3); the plate: 1 plate + 2 co-moving dummy layers on
# its dry side (METHOD §5.4).
startTime: 0
spacing: 1.0e-3
# Fluid leaving the domain is removed (counted; leavingDomain), so are boundary particles. The tank's
# top is open and the splash does not stay in it: the run-up at the right wall climbs to
# y = 0.41 m (t = 0.47 s), water spills over the right wall's top from t = 0.53 s and spray flies
# over the left wall's top (at y = 0.29 m, t = 0.56 s). So the domain reaches well above and
# beside the tank; the plate's particles are removed at its top (0.5 m), not at the tank top
# (README.md).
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
