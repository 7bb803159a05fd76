# constant/testProperties.yaml of bad-input case 20-fractional-timeStep-writeInterval
kick: 0.02
courant: 0.2
spacing: 0.01
