# Bad-input case 108-centroidProbe-no-length: centroidProbe without --length on a case without a centroid entry
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
