# The defaults of METHOD.md except two, both needed by a closed viscous channel:
#   laplacianNormalisation: lattice   the paper's Laplacian (kappa_L = 1) diffuses 29 % too fast
#                                     (METHOD §3.3): u_max would settle 23 % low
#   ppe.compressibility: 1.0e-6       no free surface, so no Dirichlet particle: the PPE is
#                                     singular without it (METHOD §4.1). Water's 0.45e-9 1/Pa
#                                     leaves ICCG stagnating above its tolerance at these
#                                     spacings (alpha/dt^2 ~ 5e-8 of the diagonal); 1e-6 1/Pa is
#                                     a sound speed of 32 m/s, Mach 1e-6 at u_max
laplacianNormalisation: lattice
ppe: { source: div_proj, compressibility: 1.0e-6, clipNegative: true }
