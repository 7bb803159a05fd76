# Bad-input case 21-duplicate-model: a plugin registers functionObject fieldMinMax again
solver: testParticles
libs: ["@TEST_PLUGIN@", "@DUP_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
