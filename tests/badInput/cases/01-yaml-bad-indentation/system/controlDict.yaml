# Bad-input case 01-yaml-bad-indentation: maxDeltaT indented under deltaT
solver: testParticles
libs: ["@TEST_PLUGIN@"]
endTime: 0.05
deltaT: 0.001
  maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
