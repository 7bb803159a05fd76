# system/controlDict.yaml of bad-input case 13-lib-not-found: library that does not exist
solver: testParticles
libs: ["@TEST_PLUGIN@", "libs/libnoSuchModels.so"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
