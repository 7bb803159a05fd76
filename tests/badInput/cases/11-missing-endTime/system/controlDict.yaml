# Bad-input case 11-missing-endTime: no endTime
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
