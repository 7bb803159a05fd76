# The paper's coupling (METHOD §9-10.7): DEM contacts on, PMS with the particles' inertia.
collisions: on
pms: { inertia: particles, omega: direct, solidVelocity: rigid }
