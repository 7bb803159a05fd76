# Bad-input case 120: the cylinder, perturbed by up to 3 mm (1.5 dl; seed 1 moves it by about
# 2 mm), takes its solid particles into the fluid that bodyParticles left around it: fluid and
# solid particles closer than half the spacing, which only checkCase (and the run) can see.
startTime: 0
spacing: 2.0e-3
domain: { min: [-0.008, -0.008], max: [0.128, 0.2] }
generators:
  water:
    type: fluidBlock
    fluidBlock: { min: [0, 0], max: [0.12, 0.08] }
  tank:
    type: tank
    tank: { min: [0, 0], max: [0.12, 0.12], walls: [floor, left, right] }
  cylinder:
    type: disc
    disc: { centre: [0.06, 0.04], diameter: 0.02 }
  solid:
    type: bodyParticles
perturbation: { amplitude: 3.0e-3, seed: 1 }
