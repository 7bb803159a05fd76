# system/controlDict.yaml of bad-input case 11-include-outside-case: include outside the case
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
include: ../../outside.yaml
