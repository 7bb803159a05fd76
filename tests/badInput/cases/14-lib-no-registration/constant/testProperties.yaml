# constant/testProperties.yaml of bad-input case 14-lib-no-registration
kick: 0.02
courant: 0.2
spacing: 0.01
