# a tolerance is positive
pressure: { type: iccg, iccg: { tolerance: -1.0e-9 } }
