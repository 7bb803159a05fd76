# Bad-input case 32-functionObject-fractional-writeInterval: function object with writeControl timeStep and writeInterval 0.5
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
    writeControl: timeStep
    writeInterval: 0.5
    fieldMinMax: { fields: [velocity] }
