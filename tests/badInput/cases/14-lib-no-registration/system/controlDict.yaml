# system/controlDict.yaml of bad-input case 14-lib-no-registration: not a plugin
solver: testParticles
libs: ["@TEST_PLUGIN@", "@NOREG_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
