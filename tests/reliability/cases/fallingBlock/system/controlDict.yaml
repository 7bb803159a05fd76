# Failure case (numericalFailure.sh fluidLeavesDomain and fluidLost): a block of water without a tank falls
# out of the domain (its bottom crosses y = -0.016 m at about t = 0.057 s).
solver: fvpFlow
startFrom: latestTime
endTime: 0.1
deltaT: 1.0e-4
maxDeltaT: 1.0e-4
writeControl: adjustableRunTime
writeInterval: 0.02
