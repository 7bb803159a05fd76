# system/controlDict.yaml of bad-input case 02-yaml-unclosed-bracket: unclosed bracket
solver: testParticles
libs: ["@TEST_PLUGIN@"
endTime: 0.05
deltaT: 0.001
writeControl: adjustableRunTime
writeInterval: 0.01
