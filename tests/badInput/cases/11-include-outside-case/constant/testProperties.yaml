# constant/testProperties.yaml of bad-input case 11-include-outside-case
kick: 0.02
courant: 0.2
spacing: 0.01
