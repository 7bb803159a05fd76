collisions: on
pms: { inertia: particles, omega: direct, solidVelocity: rigid }
