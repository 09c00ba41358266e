name: r9a-child-kitchen
batch: "reading-r9a"
style: "child"
description: >
  Its breakfast. Mummy has the big cup and I have my cup with the cat on it. There is cereal in my
  bowl and there is a spoon in it too. Daddy has toast on a plate. Theres a banana and another
  banana and the juice. The juice is orange juice.
requests:
  - text: the cup with the cat
    targets: [cup-2]
  - text: the big cup
    targets: [cup-1]
  - text: a banana
    targets: [banana-1, banana-2]
  - text: the spoon
    targets: [spoon-1]
  - text: the toast
    targets: [toast-1]
  - text: the juice
    targets: [juice-1]
objects:
  - id: cup-1
    category: cup
    position: [-0.35, 0.30, 0.06]
    size: 2
  - id: cup-2
    category: cup
    position: [0.10, 0.10, 0.04]
    size: 1
    pattern: cat
  - id: bowl-1
    category: bowl
    position: [0.0, 0.18, 0.04]
    contents: cereal
  - id: spoon-1
    category: spoon
    position: [0.02, 0.18, 0.06]
    in: bowl-1
  - id: plate-1
    category: plate
    position: [0.35, 0.30, 0.01]
  - id: toast-1
    category: toast
    position: [0.35, 0.30, 0.02]
    rests_on: plate-1
  - id: banana-1
    category: banana
    position: [-0.10, 0.50, 0.02]
  - id: banana-2
    category: banana
    position: [-0.02, 0.50, 0.02]
  - id: juice-1
    category: juice
    position: [0.15, 0.50, 0.10]
    kind: orange juice
