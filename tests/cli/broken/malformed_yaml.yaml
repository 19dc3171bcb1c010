# expect: (syntax)
dimension: 2
domain: {box: {min: [0, 0], max: [1, 1]}, spacing: 0.1
horizon: {factor: 3}
