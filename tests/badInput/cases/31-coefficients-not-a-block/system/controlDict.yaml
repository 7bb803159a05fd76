# Bad-input case 31-coefficients-not-a-block: the fieldMinMax coefficients are a list, not a block
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
functions:
  minMax:
    type: fieldMinMax
    fieldMinMax: [velocity]
