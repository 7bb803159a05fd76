# Bad-input case 85-checkCase-fixed-step-write-interval: adjustTimeStep false, writeInterval 0.0125 is not a multiple of deltaT 0.01
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.01
adjustTimeStep: false
writeControl: adjustableRunTime
writeInterval: 0.0125
functions:
  minMax:
    type: fieldMinMax
    writeControl: runTime
    writeInterval: 0.015
    fieldMinMax: { fields: [velocity] }
