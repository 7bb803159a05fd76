# Bad-input case 17-include-missing-file: endTime comes from an included file that does not exist
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
include: times.yaml
