# No walls: nothing holds the disc.
deltaT: 1.0e-5
domain: { min: [0, 0], max: [0.1, 0.1] }
