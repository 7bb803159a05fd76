# constant/testProperties.yaml of bad-input case 01-yaml-bad-indentation
kick: 0.02
courant: 0.2
spacing: 0.01
