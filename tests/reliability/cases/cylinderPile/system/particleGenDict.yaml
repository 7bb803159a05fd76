# 3 layers of alternately 6 and 5 cylinders (D = 1 cm) against the plate at x = 0.06 m.
startTime: 0
domain: { min: [0, 0], max: [0.26, 0.26] }
generators:
  stack:
    type: cylinderLayers
    cylinderLayers: { layers: 3, firstRow: 6, diameter: 0.01, material: 0, origin: [0, 0] }
