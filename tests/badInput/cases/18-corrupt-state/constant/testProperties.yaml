# constant/testProperties.yaml of bad-input case 18-corrupt-state
kick: 0.02
courant: 0.2
spacing: 0.01
