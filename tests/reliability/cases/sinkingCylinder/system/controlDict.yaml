# Crash-safety case (killRestart.sh): an aluminium cylinder sinking in a small tank, coarse
# (dl = 4 mm), written every 0.002 s so that kills often hit a write.
solver: fvpDemFlow
startFrom: latestTime
endTime: 0.04
deltaT: 2.0e-4
maxDeltaT: 2.0e-4
writeControl: adjustableRunTime
writeInterval: 0.002
logInterval: 1
functions:
  body:
    type: centroid
    writeControl: adjustableRunTime
    writeInterval: 0.001
    centroid: { length: 1.0 }
