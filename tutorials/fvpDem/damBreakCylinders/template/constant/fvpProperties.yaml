# Water (Zhang et al. 2009 §3.2) and the plate pulled up at 2 m/s from t = 0 (METHOD §5.4).
fluid: { density: 1000, viscosity: 1.0e-3 }   # kg/m^3, Pa s
gravity: [0, -9.81]
motion:
  plate: { type: translate, translate: { startTime: 0, velocity: [0, 2] } }
