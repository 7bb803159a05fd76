# pressureGradient: 'pmax' is not an option
pressureGradient: pmax
