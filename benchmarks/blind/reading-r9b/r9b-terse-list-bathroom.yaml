name: r9b-terse-list-bathroom
batch: "reading-r9b"
style: "terse-list"
description: >
  toothbrush, toothpaste, razor, green towel, blue towel, soap dish w/ soap, comb
requests:
  - text: the green towel
    targets: [towel-1]
  - text: can I have a towel
    targets: [towel-1, towel-2]
  - text: soap
    targets: [soap-1]
  - text: my razor
    targets: [razor-1]
objects:
  - {id: toothbrush-1, category: toothbrush, position: [-0.3, 0.2, 0.01]}
  - {id: toothpaste-1, category: toothpaste, position: [-0.22, 0.22, 0.02]}
  - {id: razor-1, category: razor, position: [-0.1, 0.15, 0.01]}
  - {id: towel-1, category: towel, color: green, position: [0.1, 0.3, 0.03]}
  - {id: towel-2, category: towel, color: blue, position: [0.3, 0.3, 0.03]}
  - {id: dish-1, category: soap dish, position: [0.0, 0.4, 0.01]}
  - {id: soap-1, category: soap, in: dish-1, position: [0.0, 0.4, 0.03]}
  - {id: comb-1, category: comb, position: [0.25, 0.1, 0.01]}
