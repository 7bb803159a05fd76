# Put beside the case copy by the harness: it exists, but is outside the case.
endTime: 0.05
