# Plane channel 0 < y < L = 1 mm, periodic along x, dl = L / @RES@.
#
# The no-slip wall of a row of zero-velocity wall particles (with its two dummy rows) sits on
# that row, not half a spacing beyond it: so the wall particles are put ON y = 0 and y = L.
# The tank places its wall layer dl/2 outside its min/max lines (cell-centred, METHOD §5.3),
# hence min.y = @WMIN@ and max.y = @WMAX@ here; the fluid block with the same lines fills the
# @ROWS@ rows in between.
startTime: 0
spacing: @DL@
domain: { min: [0, @DYMIN@], max: [@LX@, @DYMAX@] }
generators:
  water:
    type: fluidBlock
    fluidBlock: { min: [0, @WMIN@], max: [@LX@, @WMAX@] }
  walls:
    type: tank
    tank: { min: [0, @WMIN@], max: [@LX@, @WMAX@], walls: [floor, top] }
