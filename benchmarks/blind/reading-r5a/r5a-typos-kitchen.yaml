name: r5a-typos-kitchen
batch: "reading-r5a"
style: "typos"
description: >
  Theres a choping board with a knfie on it, two tomatos next to it, a bowl of
  cereal with a spoon in it, the kettel, a mugg that says Best Mom on it and
  one lemmon.
requests:
  - text: the kettle
    targets: [kettle-1]
  - text: a tomato
    targets: [tomato-1, tomato-2]
  - text: the Best Mom mug
    targets: [mug-1]
  - text: the spoon
    targets: [spoon-1]
  - text: the lime
    targets: []
  - text: the knife
    targets: [knife-1]
  - text: my cereal
    targets: [bowl-1]
objects:
  - {id: board-1, category: cutting board, position: [-0.20, 0.20, 0.01]}
  - {id: knife-1, category: knife, position: [-0.20, 0.20, 0.025], rests_on: board-1}
  - {id: tomato-1, category: tomato, position: [0.02, 0.18, 0.03]}
  - {id: tomato-2, category: tomato, position: [0.08, 0.20, 0.03]}
  - {id: bowl-1, category: bowl, position: [0.30, 0.20, 0.04], contents: cereal}
  - {id: spoon-1, category: spoon, position: [0.30, 0.20, 0.06], in: bowl-1}
  - {id: kettle-1, category: kettle, position: [-0.35, 0.55, 0.10]}
  - {id: mug-1, category: mug, position: [0.10, 0.50, 0.05], text: best mom}
  - {id: lemon-1, category: lemon, position: [0.40, 0.50, 0.03]}
