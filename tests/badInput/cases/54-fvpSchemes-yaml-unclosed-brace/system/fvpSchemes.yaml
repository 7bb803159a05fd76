# the ppe block is not closed
ppe: { source: div_proj, clipNegative: true
nCorrectors: 3
