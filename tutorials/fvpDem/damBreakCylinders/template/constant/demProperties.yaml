# The dry collapse's DEM (Zhang et al. 2009, §3.1; METHOD §10.5): aluminium, dt_DEM = 1e-6 s,
# alpha_tm = 300, alpha_cn = 0.3, Poisson ratio 0.3, friction 0.3. The body mass is the mass of
# its particles (massModel particles, METHOD §10.5), as the PMS projection needs.
deltaT: 1.0e-6
bodies:
  density: [2700]
  massModel: particles
  inertiaModel: particles
  particleSpacing: @DL@
contact:
  poissonRatio: 0.3
  normal: { type: incrementalSpring, incrementalSpring: { stepsPerPeriod: 300 } }
  damping: { type: viscous, viscous: { alphaCn: 0.3 } }
  tangential: { type: incrementalCoulomb, incrementalCoulomb: { friction: 0.3 } }
walls:                       # the tank's wall lines and the plate's wet face (METHOD §10.6)
  left:   { type: fixed, start: [0, 0],    end: [0, 0.26] }
  bottom: { type: fixed, start: [0, 0],    end: [0.26, 0] }
  right:  { type: fixed, start: [0.26, 0], end: [0.26, 0.26] }
  plate:  { type: translate, start: [0.06, 0], end: [0.06, 0.14],
            translate: { startTime: 0, velocity: [0, 2] } }
