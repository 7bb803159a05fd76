# Bad-input case 102-postProcess-output-exists: the run's own output is where fvpPostProcess would write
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
