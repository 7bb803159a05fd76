# Bad-input case 20-lib-no-registration: a shared library that is not an OpenFVP plugin
solver: testParticles
libs: ["@TEST_PLUGIN@", "@NOREG_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
