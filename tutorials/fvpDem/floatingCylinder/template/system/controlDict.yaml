# A cylinder of density @RHO@ kg/m^3 released at rest in still water (METHOD §13.3 item 4).
solver: fvpDemFlow
startFrom: latestTime
endTime: 1.5                # Allrun sets it: fvpDictionary system/controlDict.yaml endTime --set <t>
deltaT: 2.0e-4
maxDeltaT: 2.0e-4
writeControl: adjustableRunTime
writeInterval: 0.25
logInterval: 100

functions:
  body:                      # the cylinder's centre
    type: centroid
    writeControl: adjustableRunTime
    writeInterval: 0.005
    centroid: { length: 1.0 }
  forces:
    type: bodyForces
    writeControl: adjustableRunTime
    writeInterval: 0.005
  level:                     # still-water level away from the body
    type: surfaceElevation
    writeControl: adjustableRunTime
    writeInterval: 0.005
    surfaceElevation: { points: [0.015, 0.105], band: 4.0e-3, bulkFraction: 0.5 }
  fluid:
    type: fluidStatistics
    writeControl: adjustableRunTime
    writeInterval: 0.01
  vtk:
    type: vtkWrite
    writeControl: adjustableRunTime
    writeInterval: 0.05
