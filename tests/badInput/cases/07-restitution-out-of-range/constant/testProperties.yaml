# constant/testProperties.yaml of bad-input case 07-restitution-out-of-range
kick: 0.02
courant: 0.2
spacing: 0.01
restitution: 1.5
