# Crash-safety case (killRestart.sh): the cylinderCollapse tutorial's contact law at
# dt_DEM = 1e-6 s (the run must last long enough, about a second, to be killed mid-way on an idle
# machine); the plate goes at t = 0.02 s.
deltaT: 1.0e-6
gravity: [0, -9.81]
bodies:
  density: [2700]
  massModel: disc
  inertiaModel: disc
contact:
  poissonRatio: 0.3
  normal: { type: incrementalSpring, incrementalSpring: { stepsPerPeriod: 300 } }
  damping: { type: viscous, viscous: { alphaCn: 0.3 } }
  tangential: { type: incrementalCoulomb, incrementalCoulomb: { friction: 0.3 } }
walls:                       # the tank (0.26 m x 0.26 m) and the plate, with the bodies' contact law
  left:   { type: fixed, start: [0, 0],    end: [0, 0.26] }
  bottom: { type: fixed, start: [0, 0],    end: [0.26, 0] }
  right:  { type: fixed, start: [0.26, 0], end: [0.26, 0.26] }
  plate:  { type: removeAt, start: [0.06, 0], end: [0.06, 0.26], removeAt: { time: 0.02 } }
