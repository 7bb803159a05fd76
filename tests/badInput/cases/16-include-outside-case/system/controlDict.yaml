# Bad-input case 16-include-outside-case: endTime comes from a file outside the case
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
include: ../../outside.yaml
