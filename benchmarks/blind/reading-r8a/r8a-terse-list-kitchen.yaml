name: r8a-terse-list-kitchen
batch: "reading-r8a"
style: "terse-list"
description: >
  Blue mug, two teaspoons, bowl with three lemons, bread knife, cutting board, kettle, a tea towel.
requests:
  - text: pass me a spoon
    targets: [teaspoon-1, teaspoon-2]
  - text: can I have a lemon
    targets: [lemon-1, lemon-2, lemon-3]
  - text: the blue mug please
    targets: [mug-1]
  - text: hand me the bread knife
    targets: [knife-1]
  - text: the kettle
    targets: [kettle-1]
objects:
  - {id: mug-1, category: mug, position: [-0.35, 0.30, 0.05], color: blue}
  - {id: teaspoon-1, category: teaspoon, position: [-0.22, 0.22, 0.01]}
  - {id: teaspoon-2, category: teaspoon, position: [-0.18, 0.22, 0.01]}
  - {id: bowl-1, category: bowl, position: [0.00, 0.45, 0.04]}
  - {id: lemon-1, category: lemon, position: [-0.03, 0.44, 0.05], in: bowl-1}
  - {id: lemon-2, category: lemon, position: [0.03, 0.44, 0.05], in: bowl-1}
  - {id: lemon-3, category: lemon, position: [0.00, 0.48, 0.05], in: bowl-1}
  - {id: knife-1, category: knife, position: [0.15, 0.20, 0.01], kind: bread}
  - {id: cutting-board-1, category: cutting board, position: [0.30, 0.28, 0.01]}
  - {id: kettle-1, category: kettle, position: [0.40, 0.60, 0.12]}
  - {id: tea-towel-1, category: tea towel, position: [-0.40, 0.60, 0.01]}
