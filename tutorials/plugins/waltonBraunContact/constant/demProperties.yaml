# Aluminium discs, D = 1 cm; the normal law is the plugin's Walton-Braun hysteretic spring:
# loading k_1 (1000 DEM steps per period of the reference mass), unloading k_2 = k_1/e^2.
# No dashpot and no friction: the whole dissipation is the law's hysteresis, e = 0.5.
deltaT: 1.0e-6
gravity: [0, 0]
domain: { min: [-0.05, -0.05], max: [0.05, 0.05] }   # no walls: the box a body must stay in
bodies:
  density: [2700]
contact:
  normal:
    type: waltonBraun
    waltonBraun: { stepsPerPeriod: 1000, restitution: 0.5 }
  damping: { type: viscous, viscous: { normalCoefficient: 0, tangentialCoefficient: 0 } }
  tangential: { type: none }
