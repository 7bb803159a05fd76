# Bad-input case 84-checkCase-reports-every-problem: endTme, negative deltaT, misspelt function object; testProperties: restitution 1.5, kik
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTme: 0.05
deltaT: -0.001
writeControl: adjustableRunTime
writeInterval: 0.01
functions:
  minMax:
    type: fieldMinMaks
    fieldMinMaks: { fields: [velocity] }
