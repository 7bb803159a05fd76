# Failure case (numericalFailure.sh bodyLeavesDomain): a disc in free fall leaves the DEM
# domain (its centre crosses y = 0 at about t = 0.101 s).
solver: demFlow
startFrom: latestTime
endTime: 0.2
deltaT: 1.0e-3
maxDeltaT: 1.0e-3
writeControl: adjustableRunTime
writeInterval: 0.02
