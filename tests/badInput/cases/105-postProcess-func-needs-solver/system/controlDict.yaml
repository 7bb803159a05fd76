# Bad-input case 105-postProcess-func-needs-solver: --func names an object that cannot run on saved times (vtkWrite)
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
