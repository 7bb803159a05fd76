# Stability case (tests/stability): a cylinder of density @RHO@ kg/m^3 released at rest.
solver: fvpDemFlow
startFrom: latestTime
endTime: @END@
deltaT: @DT@
maxDeltaT: @DT@
writeControl: adjustableRunTime
writeInterval: @END@
logInterval: 100

functions:
  body:
    type: centroid
    writeControl: adjustableRunTime
    writeInterval: 0.005
    centroid: { length: 1.0 }
  fluid:
    type: fluidStatistics
    writeControl: adjustableRunTime
    writeInterval: 0.005
  energy:
    type: kineticEnergy
    writeControl: adjustableRunTime
    writeInterval: 0.005
  overlap:                   # DEM contact overlaps / D: the penetration into walls and bodies
    type: overlapStats
    writeControl: adjustableRunTime
    writeInterval: 0.005
