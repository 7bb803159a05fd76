# Start-up of plane Poiseuille flow: water at rest between no-slip plates, driven by a body force.
solver: fvpFlow
startFrom: latestTime
endTime: 1.0                # Allrun sets it: fvpDictionary system/controlDict.yaml endTime --set <t>
deltaT: 1.0e-4
maxDeltaT: 1.0e-4
writeControl: adjustableRunTime
writeInterval: 0.1
logInterval: 500

functions:
  profile:                    # u_x of each fluid row across the channel
    type: velocityProfile
    writeControl: adjustableRunTime
    writeInterval: 0.005
    velocityProfile: { axis: y, component: x, min: @BMIN@, max: @BMAX@, bins: @ROWS@ }
  fluid:
    type: fluidStatistics
    writeControl: adjustableRunTime
    writeInterval: 0.005
  vtk:
    type: vtkWrite
    writeControl: adjustableRunTime
    writeInterval: 0.1
