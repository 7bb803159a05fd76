pressure: { type: iccg, iccg: { tolerance: 1.0e-9, maxIterations: 2000 } }
viscous:  { type: iccg }
