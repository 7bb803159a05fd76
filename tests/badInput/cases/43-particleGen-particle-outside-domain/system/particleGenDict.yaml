# broken: the domain ends at the tank's wall lines, so the wall and dummy layers lie outside it
spacing: 0.001
domain: { min: [0, 0], max: [0.26, 0.26] }
generators:
  tank:
    type: tank
    tank: { min: [0, 0], max: [0.26, 0.26] }
