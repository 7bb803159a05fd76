fluid: { density: 1000, viscosity: @MU@ }   # kg/m^3, Pa s
gravity: [0, -9.81]
