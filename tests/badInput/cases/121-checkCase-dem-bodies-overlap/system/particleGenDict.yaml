# Bad-input case 121: two layers of touching cylinders (D = 1 cm) perturbed by up to 0.1 mm
# (1 % of D): particleGen allows the overlaps a perturbation makes (up to twice its amplitude,
# for ensembles), checkCase reports those above 1e-4 D.
startTime: 0
domain: { min: [0, 0], max: [0.26, 0.26] }
generators:
  stack:
    type: cylinderLayers
    cylinderLayers: { layers: 2, firstRow: 6, diameter: 0.01, material: 0, origin: [0.05, 0.05] }
perturbation: { amplitude: 1.0e-4, seed: 0 }
