# k_n = 2e12 N/m^2 (N/mm^2 meant?): a contact lasts under one DEM step
deltaT: 1.0e-5
bodies: { density: [2700] }
contact:
  normal: { type: incrementalSpring, incrementalSpring: { stiffness: 2.0e12 } }
walls:
  left:   { type: fixed, start: [0, 0],    end: [0, 0.26] }
  bottom: { type: fixed, start: [0, 0],    end: [0.26, 0] }
  right:  { type: fixed, start: [0.26, 0], end: [0.26, 0.26] }
