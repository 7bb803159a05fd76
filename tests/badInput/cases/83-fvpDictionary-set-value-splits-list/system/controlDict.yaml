# Bad-input case 83-fvpDictionary-set-value-splits-list: valid; the value a,b would be two list elements
solver: testParticles
libs: ["@TEST_PLUGIN@", "lib/other.so"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
