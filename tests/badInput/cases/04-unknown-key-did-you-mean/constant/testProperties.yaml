# constant/testProperties.yaml of bad-input case 04-unknown-key-did-you-mean
kick: 0.02
courant: 0.2
spacing: 0.01
