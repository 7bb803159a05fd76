# Bad-input case 81-fvpDictionary-set-missing-key: valid; the command sets endTme (a typo), which does not exist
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
    writeInterval: 2
    fieldMinMax: { fields: [velocity] }
