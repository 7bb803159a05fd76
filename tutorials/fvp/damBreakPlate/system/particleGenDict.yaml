# The paper's tank without cylinders (Zhang et al. 2009, §3.1; METHOD §13.1): a tank 0.26 m x
# 0.26 m (open top), water 0.06 m wide and 0.12 m high held by a plate at x = 0.06 m, dl = 1 mm.
# Walls: 1 wall + 2 dummy layers (METHOD §5.3); the plate: 1 plate + 2 co-moving dummy layers on
# its dry side (METHOD §5.4).
startTime: 0
spacing: 1.0e-3
# The domain's top is the tank top: plate particles above it are removed (METHOD §5.4); fluid
# leaving it would stop the run (no splash reaches it in 0.6 s, see README.md).
domain: { min: [-0.004, -0.004], max: [0.264, 0.26] }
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
