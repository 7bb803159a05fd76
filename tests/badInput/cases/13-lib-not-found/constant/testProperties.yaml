# constant/testProperties.yaml of bad-input case 13-lib-not-found
kick: 0.02
courant: 0.2
spacing: 0.01
