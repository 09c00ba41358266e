name: r5b-terse-list-kitchen-counter
batch: "reading-r5b"
style: "terse-list"
description: >
  mug, two spoons, bowl with three lemons, tea towel, kettle at the back
requests:
  - text: a spoon please
    targets: [spoon-1, spoon-2]
  - text: pass me a lemon
    targets: [lemon-1, lemon-2, lemon-3]
  - text: the mug
    targets: [mug-1]
  - text: can I have the kettle
    targets: [kettle-1]
  - text: the bowl with the lemons
    targets: [bowl-1]
objects:
  - {id: mug-1, category: mug, position: [-0.30, 0.20, 0.05]}
  - {id: spoon-1, category: spoon, position: [-0.12, 0.15, 0.01]}
  - {id: spoon-2, category: spoon, position: [-0.06, 0.15, 0.01]}
  - {id: bowl-1, category: bowl, position: [0.15, 0.28, 0.04]}
  - {id: lemon-1, category: lemon, position: [0.13, 0.27, 0.06], in: bowl-1}
  - {id: lemon-2, category: lemon, position: [0.17, 0.29, 0.06], in: bowl-1}
  - {id: lemon-3, category: lemon, position: [0.15, 0.31, 0.07], in: bowl-1}
  - {id: towel-1, category: tea towel, position: [0.38, 0.12, 0.01]}
  - {id: kettle-1, category: kettle, position: [0.00, 0.50, 0.12]}
