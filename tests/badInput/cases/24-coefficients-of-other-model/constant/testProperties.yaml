# constant/testProperties.yaml of bad-input case 24-coefficients-of-other-model
kick: 0.02
courant: 0.2
spacing: 0.01
