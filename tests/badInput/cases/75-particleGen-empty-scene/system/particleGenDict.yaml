# no generators at all
startTime: 0
domain: { min: [0, 0], max: [1, 1] }
generators: {}
