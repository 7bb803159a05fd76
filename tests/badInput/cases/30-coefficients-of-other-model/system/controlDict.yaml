# Bad-input case 30-coefficients-of-other-model: type vtkWrite with a fieldMinMax coefficient block
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
functions:
  output:
    type: vtkWrite
    writeInterval: 10
    fieldMinMax:
      fields: [velocity]
