# constant/testProperties.yaml of bad-input case 12-include-missing-file
kick: 0.02
courant: 0.2
spacing: 0.01
