# Bad-input case 22-startTime-no-directory: startFrom: startTime, but there is no time directory 0.5
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: startTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
startTime: 0.5
