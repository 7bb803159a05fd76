# Bad-input case 07-solver-without-libs: the library providing the solver is not in libs:
solver: testParticles
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
