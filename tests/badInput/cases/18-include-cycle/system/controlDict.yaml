# Bad-input case 18-include-cycle: system/common.yaml includes this file again
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
include: common.yaml
