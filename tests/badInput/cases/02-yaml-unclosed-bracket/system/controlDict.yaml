# Bad-input case 02-yaml-unclosed-bracket: the list of libs is not closed
solver: testParticles
libs: ["@TEST_PLUGIN@"
endTime: 0.05
deltaT: 0.001
writeControl: adjustableRunTime
writeInterval: 0.01
