# Bad-input case 111-fvpEnsemble-member-count-not-a-number: a valid case, but -n abc; -o ensemble inside the case, so the tree check sees an output directory made before the refusal
solver: demFlow
startFrom: latestTime
endTime: 0.002
deltaT: 1.0e-3
maxDeltaT: 1.0e-3
writeControl: adjustableRunTime
writeInterval: 0.001
