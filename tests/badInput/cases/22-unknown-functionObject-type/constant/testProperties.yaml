# constant/testProperties.yaml of bad-input case 22-unknown-functionObject-type
kick: 0.02
courant: 0.2
spacing: 0.01
