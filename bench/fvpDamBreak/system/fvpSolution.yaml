pressure: { type: @SOLVER@ }
viscous: { type: iccg, iccg: { tolerance: 1.0e-10 } }
