# Bad-input case 27-deltaT-above-maxDeltaT: deltaT larger than maxDeltaT
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.02
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
