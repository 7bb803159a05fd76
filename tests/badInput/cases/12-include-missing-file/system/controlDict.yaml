# system/controlDict.yaml of bad-input case 12-include-missing-file: include of a missing file
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
include: times.yaml
