# Bad-input case 09-restitution-out-of-range: valid; constant/testProperties.yaml has restitution 1.5
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
