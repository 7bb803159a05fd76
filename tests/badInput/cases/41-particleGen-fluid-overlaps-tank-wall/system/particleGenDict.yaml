# broken: the fluid block starts one spacing left of the tank's left wall line (its particles sit on the wall layer)
spacing: 0.001
domain: { min: [-0.003, -0.003], max: [0.263, 0.263] }
generators:
  tank:
    type: tank
    tank: { min: [0, 0], max: [0.26, 0.26] }
  water:
    type: fluidBlock
    fluidBlock: { min: [-0.001, 0], max: [0.06, 0.12] }
