# Bad-input case 03-yaml-tab-indentation: a tab indents a function object entry
solver: testParticles
libs: ["@TEST_PLUGIN@"]
endTime: 0.05
deltaT: 0.001
writeInterval: 10
functions:
  minMax:
	type: fieldMinMax
