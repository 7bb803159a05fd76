# gravity must be a vector
fluid: { density: 1000 }
gravity: -9.81
