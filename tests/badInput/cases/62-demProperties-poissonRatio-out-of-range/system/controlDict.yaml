# Bad-input case 62-demProperties-poissonRatio-out-of-range: the first line of the broken file says what is wrong.
solver: demFlow
startFrom: latestTime
endTime: 0.002
deltaT: 1.0e-3
maxDeltaT: 1.0e-3
writeControl: adjustableRunTime
writeInterval: 0.001
