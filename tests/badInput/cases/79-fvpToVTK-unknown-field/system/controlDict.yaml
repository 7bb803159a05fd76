# fvpToVTK --fields names a field the states do not have
solver: testParticles
libs: ["@TEST_PLUGIN@"]
endTime: 1
deltaT: 0.01
writeInterval: 0.1
