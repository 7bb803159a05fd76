# density below zero
fluid: { density: -1000, viscosity: 1.0e-3 }
