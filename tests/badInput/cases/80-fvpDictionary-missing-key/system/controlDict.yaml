# Bad-input case 80-fvpDictionary-missing-key: valid; the command asks for writeInteral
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
