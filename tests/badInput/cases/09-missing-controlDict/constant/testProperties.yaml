# constant/testProperties.yaml of bad-input case 09-missing-controlDict
kick: 0.02
courant: 0.2
spacing: 0.01
