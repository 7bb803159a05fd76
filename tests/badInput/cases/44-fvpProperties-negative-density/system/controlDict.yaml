# fluid.density below zero
solver: fvpFlow
startFrom: latestTime
endTime: 0.002
deltaT: 1.0e-4
maxDeltaT: 1.0e-4
writeControl: adjustableRunTime
writeInterval: 0.001
