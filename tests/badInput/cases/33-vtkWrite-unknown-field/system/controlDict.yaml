# Bad-input case 33-vtkWrite-unknown-field: vtkWrite of a particle field the solver does not have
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
    writeControl: runTime
    writeInterval: 0.02
    vtkWrite: { fields: [velocity, pressure] }
