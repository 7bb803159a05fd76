# Two equal aluminium discs collide head-on (no gravity, no friction) with the contact law of a
# plugin: `libs:` loads it before constant/demProperties.yaml names its model `waltonBraun`.
solver: demFlow
libs: ["plugin/build/libwaltonBraun.so"]   # relative to the case; Allrun builds it
startFrom: latestTime
endTime: 6.0e-4
deltaT: 1.0e-6             # driver step = the DEM step: the function objects see every step
maxDeltaT: 1.0e-6
writeControl: adjustableRunTime
writeInterval: 1.0e-4
logInterval: 100

functions:
  energy:                  # maxSpeed: the speed of each disc (equal and opposite)
    type: kineticEnergy
    writeControl: timeStep
    writeInterval: 1
  overlap:                 # contacts: 1 while the discs touch (the contact time)
    type: overlapStats
    writeControl: timeStep
    writeInterval: 1
