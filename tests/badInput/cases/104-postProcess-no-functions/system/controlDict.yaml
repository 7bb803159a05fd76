# Bad-input case 104-postProcess-no-functions: fvpPostProcess on a case without function objects
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
