# Includes the controlDict that includes it: a cycle.
include: controlDict.yaml
endTime: 0.05
