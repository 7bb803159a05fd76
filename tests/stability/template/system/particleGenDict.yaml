# Stability case (tests/stability): one cylinder of diameter @D@ m in a tank 0.08 m x 0.08 m with
# water 0.048 m deep, dl = @DL@ m; its centre and density come from the case table.
startTime: 0
spacing: @DL@
domain: { min: [-0.02, -0.02], max: [0.1, 0.14] }
generators:
  water:
    type: fluidBlock
    fluidBlock: { min: [0, 0], max: [0.08, 0.048] }
  tank:
    type: tank
    tank: { min: [0, 0], max: [0.08, 0.08], walls: [floor, left, right] }
  cylinder:
    type: disc
    disc: { centre: [@XC@, @YC@], diameter: @D@ }
  solid:
    type: bodyParticles
