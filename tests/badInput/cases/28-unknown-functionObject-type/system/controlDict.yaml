# Bad-input case 28-unknown-functionObject-type: misspelt function object type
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
    type: fieldMinMaks
    fieldMinMaks: { fields: [velocity] }
