# Bad-input case 122-checkCase-dem-bodies-outside-domain: the domain of constant/demProperties.yaml is above the bodies (as case 68, for checkCase).
solver: demFlow
startFrom: latestTime
endTime: 0.002
deltaT: 1.0e-3
maxDeltaT: 1.0e-3
writeControl: adjustableRunTime
writeInterval: 0.001
