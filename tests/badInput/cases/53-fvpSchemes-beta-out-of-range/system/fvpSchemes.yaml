# beta is a fraction of n0 in [0.5, 1]
freeSurface: { beta: 1.5 }
