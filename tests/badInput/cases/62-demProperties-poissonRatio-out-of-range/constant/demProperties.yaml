# nu must be below 0.5
deltaT: 1.0e-5
bodies: { density: [2700] }
contact:
  poissonRatio: 0.5
  normal: { type: incrementalSpring }
walls:
  left:   { type: fixed, start: [0, 0],    end: [0, 0.26] }
  bottom: { type: fixed, start: [0, 0],    end: [0.26, 0] }
  right:  { type: fixed, start: [0.26, 0], end: [0.26, 0.26] }
