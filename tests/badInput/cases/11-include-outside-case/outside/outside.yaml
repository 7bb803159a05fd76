# beside the case copy, outside the case directory
endTime: 0.05
