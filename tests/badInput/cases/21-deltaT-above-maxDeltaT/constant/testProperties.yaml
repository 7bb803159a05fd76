# constant/testProperties.yaml of bad-input case 21-deltaT-above-maxDeltaT
kick: 0.02
courant: 0.2
spacing: 0.01
