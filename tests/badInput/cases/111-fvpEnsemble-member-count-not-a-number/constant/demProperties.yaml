# A valid DEM case: the error is on the command line.
deltaT: 1.0e-5
bodies: { density: [2700] }
