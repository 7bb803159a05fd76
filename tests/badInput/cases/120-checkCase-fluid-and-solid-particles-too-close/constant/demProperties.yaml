# The cylinder's material and the paper's contact law (METHOD §10.5); the DEM mass is the mass
# of the body's particles (massModel particles, particleSpacing = dl), as the PMS needs.
deltaT: 1.0e-6
bodies:
  density: [1000]
  massModel: particles
  inertiaModel: particles
  particleSpacing: 2.0e-3
contact:
  poissonRatio: 0.3
  normal: { type: incrementalSpring, incrementalSpring: { stepsPerPeriod: 300 } }
  damping: { type: viscous, viscous: { alphaCn: 0.3 } }
  tangential: { type: incrementalCoulomb, incrementalCoulomb: { friction: 0.3 } }
walls:                       # the tank's wall lines
  left:   { type: fixed, start: [0, 0],    end: [0, 0.12] }
  bottom: { type: fixed, start: [0, 0],    end: [0.12, 0] }
  right:  { type: fixed, start: [0.12, 0], end: [0.12, 0.12] }
