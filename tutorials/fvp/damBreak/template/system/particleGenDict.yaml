# Dam break: a water column of width a and height n^2 a against the left wall of a tank of
# length L (open top), cell-centred walls of 1 wall + 2 dummy layers (METHOD §5.3).
# Allrun fills in the @...@ values for each case and resolution.
startTime: 0
spacing: @DL@                          # m, dl = a / (a/dl)
domain: { min: [@XMIN@, @YMIN@], max: [@XMAX@, @YMAX@] }
generators:
  water:
    type: fluidBlock
    fluidBlock: { min: [0, 0], max: [@A@, @H@] }
  tank:
    type: tank
    tank: { min: [0, 0], max: [@L@, @W@], walls: [floor, left, right] }
