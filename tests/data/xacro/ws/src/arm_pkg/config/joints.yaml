shoulder: {lower: -1.5, upper: 1.5, effort: 20.0, velocity: 2.0}
elbow: {lower: -2.0, upper: 2.0, effort: 10.0, velocity: 3.0}
