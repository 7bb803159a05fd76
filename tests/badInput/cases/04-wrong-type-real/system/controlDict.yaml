# Bad-input case 04-wrong-type-real: a word where deltaT needs a real number
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: small
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
