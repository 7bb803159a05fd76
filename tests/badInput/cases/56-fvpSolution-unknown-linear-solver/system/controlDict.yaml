# Bad-input case 56-fvpSolution-unknown-linear-solver: the first line of the broken file says what is wrong.
solver: fvpFlow
startFrom: latestTime
endTime: 0.002
deltaT: 1.0e-4
maxDeltaT: 1.0e-4
writeControl: adjustableRunTime
writeInterval: 0.001
