# Layers of alternately 6 and 5 touching cylinders (D = 1 cm), the bottom row of 6 on the floor
# between the left wall (x = 0) and the plate (x = 0.06 m). Allrun sets 'layers'.
startTime: -1
domain: { min: [0, 0], max: [0.26, 0.26] }
generators:
  stack:
    type: cylinderLayers
    cylinderLayers:
      layers: 12
      firstRow: 6
      diameter: 0.01
      material: 0
      origin: [0, 0]
perturbation: { amplitude: 0, seed: 0 }
