# system/controlDict.yaml of bad-input case 03-wrong-type-real: a word for a real
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: small
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
