# Water (Zhang et al. 2009, METHOD §13.1).
fluid: { density: 1000, viscosity: 1.0e-3 }   # kg/m^3, Pa s
gravity: [0, -9.81]
