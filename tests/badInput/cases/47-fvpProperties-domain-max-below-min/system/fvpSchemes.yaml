kernel: { type: fvpAsin }
nCorrectors: 3
