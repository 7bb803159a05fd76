# an iteration count is a whole number
pressure: { type: iccg, iccg: { maxIterations: 2.5 } }
