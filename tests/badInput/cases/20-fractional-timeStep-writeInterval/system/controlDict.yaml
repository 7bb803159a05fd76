# system/controlDict.yaml of bad-input case 20-fractional-timeStep-writeInterval: fractional steps
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: timeStep
writeInterval: 2.5
