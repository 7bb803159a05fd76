# The paper's coupling (METHOD §9-10.7); Allrun sets collisions on (DEM) or off (no DEM).
collisions: @COLLISIONS@
pms: { inertia: particles, omega: direct, solidVelocity: rigid }
