# 'inertias' misspelt
pms: { inertias: particles }
