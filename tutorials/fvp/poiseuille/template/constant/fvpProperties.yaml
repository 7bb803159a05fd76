# Water; the body force F = 2e-4 m/s^2 along x as gravity (Morris, Fox & Zhu 1997 set:
# L = 1 mm, nu = 1e-6 m^2/s, u_max = F L^2 / (8 nu) = 2.5e-5 m/s, tstar = nu t / L^2 = t / s).
fluid: { density: 1000, viscosity: 1.0e-3 }   # kg/m^3, Pa s
gravity: [2.0e-4, 0]
# Periodic along x: the period is domain.min.x .. domain.max.x, @NX@ spacings (>= 3 r_e).
domain: { min: [0, @DYMIN@], max: [@LX@, @DYMAX@] }
periodic: [true, false]
