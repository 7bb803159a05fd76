# Water at rest for 1 s: bottom pressure against rho g h, residual velocity, wall forces.
solver: fvpFlow
startFrom: latestTime
endTime: 1.0
deltaT: 1.0e-4
maxDeltaT: 1.0e-4
writeControl: adjustableRunTime
writeInterval: 0.1
logInterval: 100

functions:
  bottom:                     # pressure at the floor, centre and quarter points
    type: pressureProbes
    writeControl: adjustableRunTime
    writeInterval: 0.005
    pressureProbes: { points: [0.03, 0.0, 0.015, 0.0, 0.03, 0.06] }
  walls:
    type: wallForces
    writeControl: adjustableRunTime
    writeInterval: 0.005
  fluid:
    type: fluidStatistics
    writeControl: adjustableRunTime
    writeInterval: 0.005
  vtk:
    type: vtkWrite
    writeControl: adjustableRunTime
    writeInterval: 0.05
