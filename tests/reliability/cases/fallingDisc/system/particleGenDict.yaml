# One disc (D = 1 cm) at rest 5 cm above the bottom of the domain.
startTime: 0
domain: { min: [0, 0], max: [0.1, 0.1] }
generators:
  disc:
    type: disc
    disc: { centre: [0.05, 0.05], diameter: 0.01 }
