# Bad-input case 71-coupling-collisions-invalid: the first line of the broken file says what is wrong.
solver: fvpDemFlow
startFrom: latestTime
endTime: 0.002
deltaT: 2.0e-4
maxDeltaT: 2.0e-4
writeControl: adjustableRunTime
writeInterval: 0.001
