# constant/testProperties.yaml of bad-input case 02-yaml-unclosed-bracket
kick: 0.02
courant: 0.2
spacing: 0.01
