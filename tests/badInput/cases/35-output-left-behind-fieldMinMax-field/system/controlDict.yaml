# Bad-input case 35-output-left-behind-fieldMinMax-field: vtkWrite runs first, then fieldMinMax fails on an unknown field
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
functions:
  vtk:
    type: vtkWrite
    vtkWrite: { fields: [velocity] }
  minMax:
    type: fieldMinMax
    fieldMinMax: { fields: [pressure] }
