fluid: { density: 1000, viscosity: 1.0e-3 }
gravity: [0, -9.81]
