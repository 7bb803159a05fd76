# Bad-input case 10-invalid-startFrom-option: lastTime is not an option of startFrom
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: lastTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
