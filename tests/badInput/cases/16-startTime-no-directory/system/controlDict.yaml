# system/controlDict.yaml of bad-input case 16-startTime-no-directory: startTime without a directory
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: startTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
startTime: 0.5
