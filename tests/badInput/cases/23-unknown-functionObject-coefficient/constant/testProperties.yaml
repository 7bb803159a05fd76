# constant/testProperties.yaml of bad-input case 23-unknown-functionObject-coefficient
kick: 0.02
courant: 0.2
spacing: 0.01
