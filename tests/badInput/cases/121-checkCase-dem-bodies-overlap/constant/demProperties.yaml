deltaT: 1.0e-5
bodies: { density: [2700] }
contact:
  normal: { type: incrementalSpring }
walls:
  left:   { type: fixed, start: [0, 0],    end: [0, 0.26] }
  bottom: { type: fixed, start: [0, 0],    end: [0.26, 0] }
  right:  { type: fixed, start: [0.26, 0], end: [0.26, 0.26] }
