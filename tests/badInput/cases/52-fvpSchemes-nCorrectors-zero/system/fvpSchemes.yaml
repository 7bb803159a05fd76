# at least one PISO corrector
nCorrectors: 0
