# The water column released by the plate pulled up at 2 m/s from t = 0 (no settling phase).
solver: fvpFlow
startFrom: latestTime
endTime: 0.6
deltaT: 1.0e-4
maxDeltaT: 1.0e-4
writeControl: adjustableRunTime
writeInterval: 0.05
logInterval: 50

functions:
  front:                      # surge front of the bulk (n >= 0.8 n0: spray excluded)
    type: surgeFront
    writeControl: adjustableRunTime
    writeInterval: 0.002
    surgeFront: { origin: [0, 0] }
  height:                     # residual column height at the left wall
    type: columnHeight
    writeControl: adjustableRunTime
    writeInterval: 0.002
    columnHeight: { origin: [0, 0] }
  probes:                     # floor pressure under the column and near the right wall
    type: pressureProbes
    writeControl: adjustableRunTime
    writeInterval: 0.002
    pressureProbes: { points: [0.03, 0, 0.2, 0] }
  walls:                      # force on every group: tank.floor, tank.left, tank.right, plate
    type: wallForces
    writeControl: adjustableRunTime
    writeInterval: 0.002
  fluid:
    type: fluidStatistics
    writeControl: adjustableRunTime
    writeInterval: 0.002
  vtk:
    type: vtkWrite
    writeControl: adjustableRunTime
    writeInterval: 0.01
