name: r14b-typos-kitchen
batch: "reading-r14b"
style: "typos"
description: >-
  Theres a cuting board on the left with a big knfie on it and half an onoin.
  Next to it is the kettel, wich is still warm. Two mugs, a red one and a wite
  one, and the white one has a teabag in it allready. A bowl of bananas (three
  of them, one is prety brown) and a jar of coffe at the back.
requests:
  - text: the red mug
    targets: [mug-1]
  - text: a mug
    targets: [mug-1, mug-2]
  - text: the brown banana
    targets: [banana-3]
  - text: a banan
    targets: [banana-1, banana-2, banana-3]
  - text: the knife
    targets: [knife-1]
  - text: the kettle
    targets: [kettle-1]
  - text: the coffee
    targets: [jar-1]
objects:
  - id: board-1
    category: cutting board
    position: [-0.35, 0.25, 0.01]
  - id: knife-1
    category: knife
    position: [-0.38, 0.25, 0.025]
    rests_on: board-1
    size: big
  - id: onion-1
    category: onion
    position: [-0.30, 0.28, 0.04]
    rests_on: board-1
    state: half
  - id: kettle-1
    category: kettle
    position: [-0.10, 0.40, 0.10]
    state: warm
  - id: mug-1
    category: mug
    position: [0.10, 0.25, 0.05]
    color: red
  - id: mug-2
    category: mug
    position: [0.22, 0.25, 0.05]
    color: white
  - id: teabag-1
    category: teabag
    position: [0.22, 0.25, 0.03]
    in: mug-2
  - id: bowl-1
    category: bowl
    position: [0.35, 0.45, 0.04]
  - id: banana-1
    category: banana
    position: [0.33, 0.45, 0.04]
    in: bowl-1
  - id: banana-2
    category: banana
    position: [0.37, 0.45, 0.04]
    in: bowl-1
  - id: banana-3
    category: banana
    position: [0.35, 0.46, 0.07]
    in: bowl-1
    color: brown
  - id: jar-1
    category: jar
    position: [0.05, 0.70, 0.07]
    contents: coffee
