# two discs 5 mm apart with D = 1 cm
startTime: 0
domain: { min: [0, 0], max: [0.2, 0.2] }
generators:
  a:
    type: disc
    disc: { centre: [0.05, 0.05], diameter: 0.01 }
  b:
    type: disc
    disc: { centre: [0.055, 0.05], diameter: 0.01 }
