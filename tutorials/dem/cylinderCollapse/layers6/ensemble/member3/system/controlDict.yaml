# Collapse of aluminium cylinder layers (Zhang et al. 2009, §3.1): the stack settles for 1 s
# against the plate (t = -1 .. 0), the plate is removed at t = 0, the layers collapse for 1.5 s.
solver: demFlow
startFrom: latestTime
endTime: 1.5
deltaT: 1.0e-3             # driver step; the DEM sub-cycles at 1e-6 s (constant/demProperties)
maxDeltaT: 1.0e-3
writeControl: adjustableRunTime
writeInterval: 0.1
logInterval: 50

functions:
  centroid:                 # eq. 48: x_aver/L, y_aver/L with L the tank length
    type: centroid
    writeControl: adjustableRunTime
    writeInterval: 0.005
    centroid: { length: 0.26 }
  arrival:                  # first cylinder at the right wall (after the plate removal)
    type: wallArrival
    wallArrival: { wall: right, startTime: 0 }
  overlap:                  # the paper's criterion: penetration below 1 % of D
    type: overlapStats
    writeControl: adjustableRunTime
    writeInterval: 0.01
  energy:
    type: kineticEnergy
    writeControl: adjustableRunTime
    writeInterval: 0.01
  vtk:
    type: vtkWrite
    writeControl: adjustableRunTime
    writeInterval: 0.05
