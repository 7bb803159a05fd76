# constant/testProperties.yaml of bad-input case 03-wrong-type-real
kick: 0.02
courant: 0.2
spacing: 0.01
