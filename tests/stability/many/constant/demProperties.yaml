deltaT: 1.0e-6
bodies:
  density: [@RHO@]
  massModel: particles
  inertiaModel: particles
  particleSpacing: @DL@
contact:
  poissonRatio: 0.3
  normal: { type: incrementalSpring, incrementalSpring: { stepsPerPeriod: @ALPHA@ } }
  damping: { type: viscous, viscous: { alphaCn: 0.3 } }
  tangential: { type: incrementalCoulomb, incrementalCoulomb: { friction: 0.3 } }
walls:
  left:   { type: fixed, start: [0, 0],    end: [0, 0.22] }
  bottom: { type: fixed, start: [0, 0],    end: [0.12, 0] }
  right:  { type: fixed, start: [0.12, 0], end: [0.12, 0.22] }
