name: r13a-terse-list-breakfast
batch: "reading-r13a"
style: "terse-list"
description: >
  kitchen table - white mug, two teaspoons, bowl with three lemons, butter knife,
  jar of marmalade, toast rack, a blue plate, salt shaker
requests:
  - text: "a spoon"
    targets: [spoon-1, spoon-2]
  - text: "pass me a lemon"
    targets: [lemon-1, lemon-2, lemon-3]
  - text: "the marmalade please"
    targets: [jar-1]
  - text: "white mug"
    targets: [mug-1]
  - text: "can I have the salt"
    targets: [shaker-1]
objects:
  - id: mug-1
    category: mug
    position: [-0.32, 0.30, 0.05]
    color: white
  - id: spoon-1
    category: spoon
    position: [-0.16, 0.22, 0.01]
    kind: teaspoon
  - id: spoon-2
    category: spoon
    position: [-0.12, 0.22, 0.01]
    kind: teaspoon
  - id: bowl-1
    category: bowl
    position: [0.22, 0.45, 0.04]
  - id: lemon-1
    category: lemon
    position: [0.19, 0.45, 0.05]
    in: bowl-1
  - id: lemon-2
    category: lemon
    position: [0.25, 0.46, 0.05]
    in: bowl-1
  - id: lemon-3
    category: lemon
    position: [0.22, 0.42, 0.05]
    in: bowl-1
  - id: knife-1
    category: knife
    position: [0.05, 0.18, 0.01]
    kind: butter knife
  - id: jar-1
    category: jar
    position: [0.38, 0.30, 0.06]
    contents: marmalade
  - id: toast-rack-1
    category: toast rack
    position: [0.00, 0.50, 0.05]
  - id: plate-1
    category: plate
    position: [-0.02, 0.28, 0.01]
    color: blue
  - id: shaker-1
    category: salt shaker
    position: [0.45, 0.55, 0.05]
