# Failure case (numericalFailure.sh ppe): water at rest in a small tank, dl = 4 mm.
solver: fvpFlow
startFrom: latestTime
endTime: 0.004
deltaT: 1.0e-4
maxDeltaT: 1.0e-4
writeControl: adjustableRunTime
writeInterval: 0.002
