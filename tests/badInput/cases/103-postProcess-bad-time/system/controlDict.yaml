# Bad-input case 103-postProcess-bad-time: --time that is not a time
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
    fieldMinMax: { fields: [velocity] }
