# Bad-input case 26-fractional-timeStep-writeInterval: writeControl timeStep counts steps: 2.5 is not a number of steps
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: timeStep
writeInterval: 2.5
