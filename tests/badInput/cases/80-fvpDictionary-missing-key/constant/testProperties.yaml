kick: 0.02
courant: 0.2
spacing: 0.01
