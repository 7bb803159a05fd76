# Bad-input case 40-solver-coefficients-in-controlDict: the solver's parameters belong in constant/
solver:
  type: testParticles
  testParticles: { restitution: 0.5 }
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
