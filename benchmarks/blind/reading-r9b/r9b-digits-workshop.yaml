name: r9b-digits-workshop
batch: "reading-r9b"
style: "digits"
description: >
  Bench: 2 screwdrivers (1 flat, 1 Phillips), a pair of pliers, 5 wood clamps, 1 tin of wax.
requests:
  - text: the Phillips screwdriver
    targets: [sd-2]
  - text: a screwdriver
    targets: [sd-1, sd-2]
  - text: pliers
    targets: [pliers-1]
  - text: a clamp
    targets: [clamp-1, clamp-2, clamp-3, clamp-4, clamp-5]
  - text: the wax
    targets: [tin-1]
objects:
  - {id: sd-1, category: screwdriver, kind: flat, position: [-0.3, 0.15, 0.01]}
  - {id: sd-2, category: screwdriver, kind: phillips, position: [-0.25, 0.15, 0.01]}
  - {id: pliers-1, category: pliers, position: [-0.05, 0.2, 0.01]}
  - {id: clamp-1, category: clamp, material: wood, position: [0.1, 0.4, 0.03]}
  - {id: clamp-2, category: clamp, material: wood, position: [0.18, 0.4, 0.03]}
  - {id: clamp-3, category: clamp, material: wood, position: [0.26, 0.4, 0.03]}
  - {id: clamp-4, category: clamp, material: wood, position: [0.34, 0.4, 0.03]}
  - {id: clamp-5, category: clamp, material: wood, position: [0.42, 0.4, 0.03]}
  - {id: tin-1, category: tin, contents: wax, position: [0.35, 0.1, 0.02]}
