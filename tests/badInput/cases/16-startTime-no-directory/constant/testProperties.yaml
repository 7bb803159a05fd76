# constant/testProperties.yaml of bad-input case 16-startTime-no-directory
kick: 0.02
courant: 0.2
spacing: 0.01
