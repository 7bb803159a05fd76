# Bad-input case 34-output-left-behind-vtkWrite-field: fieldMinMax runs first, then vtkWrite fails on an unknown field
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
  vtk:
    type: vtkWrite
    vtkWrite: { fields: [pressure] }
