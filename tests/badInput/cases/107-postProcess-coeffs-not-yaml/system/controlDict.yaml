# Bad-input case 107-postProcess-coeffs-not-yaml: --coeffs that is not YAML (no space after the colon)
solver: testParticles
libs: ["@TEST_PLUGIN@"]
startFrom: latestTime
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
writeControl: adjustableRunTime
writeInterval: 0.01
