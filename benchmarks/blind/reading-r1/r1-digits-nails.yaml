name: r1-digits-nails
batch: reading-r1
style: digits
description: "On the bench: a dozen nails scattered in a patch on the left, 2 hammers, a pair of pliers, three bolts and a couple of nuts on the right."
requests:
  - text: "a nail"
    targets: ["nail-1", "nail-2", "nail-3", "nail-4", "nail-5", "nail-6", "nail-7", "nail-8", "nail-9", "nail-10", "nail-11", "nail-12"]
  - text: "the pliers"
    targets: ["pliers-1"]
  - text: "a hammer"
    targets: ["hammer-1", "hammer-2"]
  - text: "a nut"
    targets: ["nut-1", "nut-2"]
objects:
  - {id: "nail-1", category: "nail", position: [-0.42, 0.3, 0.003]}
  - {id: "nail-2", category: "nail", position: [-0.38, 0.3, 0.003]}
  - {id: "nail-3", category: "nail", position: [-0.34, 0.3, 0.003]}
  - {id: "nail-4", category: "nail", position: [-0.3, 0.3, 0.003]}
  - {id: "nail-5", category: "nail", position: [-0.42, 0.35, 0.003]}
  - {id: "nail-6", category: "nail", position: [-0.38, 0.35, 0.003]}
  - {id: "nail-7", category: "nail", position: [-0.34, 0.35, 0.003]}
  - {id: "nail-8", category: "nail", position: [-0.3, 0.35, 0.003]}
  - {id: "nail-9", category: "nail", position: [-0.42, 0.4, 0.003]}
  - {id: "nail-10", category: "nail", position: [-0.38, 0.4, 0.003]}
  - {id: "nail-11", category: "nail", position: [-0.34, 0.4, 0.003]}
  - {id: "nail-12", category: "nail", position: [-0.3, 0.4, 0.003]}
  - {id: "hammer-1", category: "hammer", position: [-0.1, 0.35, 0.02]}
  - {id: "hammer-2", category: "hammer", position: [0.0, 0.35, 0.02]}
  - {id: "pliers-1", category: "pliers", position: [0.15, 0.35, 0.01]}
  - {id: "bolt-1", category: "bolt", position: [0.28, 0.3, 0.008]}
  - {id: "bolt-2", category: "bolt", position: [0.32, 0.3, 0.008]}
  - {id: "bolt-3", category: "bolt", position: [0.36, 0.3, 0.008]}
  - {id: "nut-1", category: "nut", position: [0.3, 0.4, 0.005]}
  - {id: "nut-2", category: "nut", position: [0.34, 0.4, 0.005]}
