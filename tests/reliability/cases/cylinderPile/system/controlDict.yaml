# Crash-safety case (killRestart.sh): 3 layers of cylinders collapsing when the plate goes at
# t = 0, written every 0.01 s so that kills often hit a write.
solver: demFlow
startFrom: latestTime
endTime: 0.4
deltaT: 1.0e-3
maxDeltaT: 1.0e-3
writeControl: adjustableRunTime
writeInterval: 0.01
logInterval: 1
functions:
  centroid:
    type: centroid
    writeControl: adjustableRunTime
    writeInterval: 0.005
    centroid: { length: 0.26 }
