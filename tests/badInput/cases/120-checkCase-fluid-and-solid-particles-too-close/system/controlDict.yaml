# Bad-input case 120-checkCase-fluid-and-solid-particles-too-close: see system/particleGenDict.yaml.
solver: fvpDemFlow
startFrom: latestTime
endTime: 0.01
deltaT: 2.0e-4
maxDeltaT: 2.0e-4
writeControl: adjustableRunTime
writeInterval: 0.01
