# system/controlDict.yaml of bad-input case 22-unknown-functionObject-type: unknown function object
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
    writeControl: timeStep
