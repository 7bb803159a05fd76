# Two layers of cylinders (D = 1 cm) on the floor of a tank 0.26 m wide.
startTime: 0
domain: { min: [0, 0], max: [0.26, 0.26] }
generators:
  stack:
    type: cylinderLayers
    cylinderLayers: { layers: 2, firstRow: 6, diameter: 0.01, material: 0, origin: [0, 0] }
