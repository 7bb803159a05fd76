# Standing wave (first sloshing mode) in a tank of length L = 0.26 m with still depth
# h = 0.12 m (the seed paper's tank and water height), open top: the water's top is
#     y = h + A cos(2 pi x / lambda),   lambda = 2 L = 0.52 m,   A = 2.4 mm (A/h = 0.02, the linear limit of validation/README),
# a crest at the left wall and a trough at the right one, at rest at t = 0.
# Cell-centred walls of 1 wall + 2 dummy layers (METHOD §5.3). Allrun fills in the @...@
# values for each resolution h/dl.
startTime: 0
spacing: @DL@                          # m, dl = h / (h/dl)
domain: { min: [@XMIN@, @YMIN@], max: [@XMAX@, @YMAX@] }
generators:
  water:
    type: fluidBlock
    fluidBlock:
      min: [0, 0]
      max: [@L@, @H@]                  # L x h: max.y is the still level
      surface: { amplitude: @A@, wavelength: @LAMBDA@, phase: 0 }
  tank:
    type: tank
    tank: { min: [0, 0], max: [@L@, @WALL@], walls: [floor, left, right] }
