# Collapse of a water column released at t = 0 (the gate removed at once).
solver: fvpFlow
startFrom: latestTime
endTime: 0.25                # Allrun sets it: fvpDictionary system/controlDict.yaml endTime --set <t>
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
    surgeFront: { columnWidth: @A@, columnHeightRatio: @N2@ }
  height:                     # residual column height at the back wall
    type: columnHeight
    writeControl: adjustableRunTime
    writeInterval: 0.002
    columnHeight: { columnWidth: @A@, columnHeightRatio: @N2@ }
  probes:                     # floor pressure under the column and at mid-tank
    type: pressureProbes
    writeControl: adjustableRunTime
    writeInterval: 0.002
    pressureProbes: { points: [@PX1@, 0, @PX2@, 0] }
  walls:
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
    writeInterval: 0.02
