# Included by controlDict.yaml
endTime: 0.05
deltaT: 0.001
maxDeltaT: 0.01
