pressure: { type: @SOLVER@ }
viscous: { type: @VISCOUS@, @VISCOUS@: { tolerance: 1.0e-10 } }
