# Bad-input case 08-negative-deltaT: deltaT must be > 0
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: -0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
