# Bad-input case 05-unknown-key-did-you-mean: endTme instead of endTime
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTme: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
