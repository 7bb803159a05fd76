# Bad-input case 19-lib-not-found: a library in libs: that does not exist
solver: testParticles
libs: ["@TEST_PLUGIN@", "lib/libnoSuchModels.so"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
