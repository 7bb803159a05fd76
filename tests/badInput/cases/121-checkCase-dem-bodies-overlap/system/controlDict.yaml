# Bad-input case 121-checkCase-dem-bodies-overlap: see system/particleGenDict.yaml.
solver: demFlow
startFrom: latestTime
endTime: 0.002
deltaT: 1.0e-3
maxDeltaT: 1.0e-3
writeControl: adjustableRunTime
writeInterval: 0.001
