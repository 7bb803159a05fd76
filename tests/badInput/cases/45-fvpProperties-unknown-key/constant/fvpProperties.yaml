# 'viscosty' misspelt
fluid: { density: 1000, viscosty: 1.0e-3 }
