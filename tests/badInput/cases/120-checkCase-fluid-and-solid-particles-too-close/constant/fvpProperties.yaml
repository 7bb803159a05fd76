fluid: { density: 1000, viscosity: 1.0e-3 }   # water, kg/m^3, Pa s
gravity: [0, -9.81]
