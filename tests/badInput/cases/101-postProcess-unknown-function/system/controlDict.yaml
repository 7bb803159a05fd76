# Bad-input case 101-postProcess-unknown-function: fvpPostProcess --func with a name that is neither an entry nor a type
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
