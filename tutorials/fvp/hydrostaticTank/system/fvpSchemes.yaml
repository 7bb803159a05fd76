# The defaults of METHOD.md, written out (every entry is optional).
kernel: { type: fvpAsin, fvpAsin: { reOverDl: 3.1 } }
pressureGradient: pmin
laplacianNormalisation: paper
nCorrectors: 3
ppe: { source: div_proj, clipNegative: true }
freeSurface: { beta: 0.97 }
viscosity: implicit
collision: { enabled: true, distance: 0.5, restitution: 0.2 }
timeStep: { courant: 0.2, recoverySteps: 20 }
# Options against the residual velocity (docs/validation/hydrostatic.md; off by default):
# ppe: { source: div_proj, clipNegative: true, projection: consistent }
# freeSurface: { beta: 0.97, kernel: { type: fvpAsin, fvpAsin: { reOverDl: 2.1 } } }
# hydrostaticSplit: true
# surfacePressureGradient: pmin
# dummyPressure: true
