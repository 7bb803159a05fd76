# the DEM step is larger than the fluid step 2e-4 s
deltaT: 1.0e-3
bodies: { density: [2700], massModel: particles, inertiaModel: particles, particleSpacing: 4.0e-3 }
walls:
  left:   { type: fixed, start: [0, 0],    end: [0, 0.08] }
  bottom: { type: fixed, start: [0, 0],    end: [0.06, 0] }
  right:  { type: fixed, start: [0.06, 0], end: [0.06, 0.08] }
