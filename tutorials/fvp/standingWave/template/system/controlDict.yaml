# Free oscillation of the first standing-wave mode, released from rest at t = 0.
solver: fvpFlow
startFrom: latestTime
endTime: 1.8                # Allrun sets it: fvpDictionary system/controlDict.yaml endTime --set <t>
deltaT: 1.0e-4
maxDeltaT: 1.0e-4
writeControl: adjustableRunTime
writeInterval: 0.5
logInterval: 500

functions:
  elevation:                  # eta at the left wall, mid-tank (the node) and the right wall
    type: surfaceElevation
    writeControl: adjustableRunTime
    writeInterval: 0.002
    # band: 1 dl (default), i.e. the column of particles next to each wall. bulkFraction 0.5
    # counts the top row (n ~ 0.73 n0 in the open, 0.8-0.9 n0 next to a wall at r_e = 3.1 dl):
    # the default 0.8 cuts through it and eta would jump by dl whenever the top particle at the
    # wall crosses 0.8 n0. Drops (n < 0.5 n0) stay out.
    surfaceElevation: { points: [0, @XMID@, @L@], reference: @H@, bulkFraction: 0.5 }
  profile:                    # eta at 13 stations x_k = (k + 1/2) L/13, bands 2 cm wide: the
    type: surfaceElevation    # surface profile, projected on the modes by plotStandingWave.py
    writeControl: adjustableRunTime
    writeInterval: 0.002
    surfaceElevation:
      points: [@PROFILE@]
      band: @BAND@
      reference: @H@
      bulkFraction: 0.5
  fluid:
    type: fluidStatistics
    writeControl: adjustableRunTime
    writeInterval: 0.01
  vtk:
    type: vtkWrite
    writeControl: adjustableRunTime
    writeInterval: 0.05
