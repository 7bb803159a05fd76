# Bad-input case 82-fvpDictionary-set-entry-of-include: valid; endTime comes from system/times.yaml
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
writeControl: adjustableRunTime
writeInterval: 0.01
include: times.yaml
