# the corners are swapped
domain: { min: [0.056, 0.08], max: [-0.016, -0.016] }
