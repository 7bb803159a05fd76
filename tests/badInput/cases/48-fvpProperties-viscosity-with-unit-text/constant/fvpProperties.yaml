# units are not part of values: Pa s is implied
fluid: { density: 1000, viscosity: 1.0e-3 Pa s }
