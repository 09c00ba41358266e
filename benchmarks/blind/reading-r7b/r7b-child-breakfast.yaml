name: r7b-child-breakfast
batch: "reading-r7b"
style: "child"
description: >
  We had breakfast. My bowl has a bunny on it and theres still some cereal in
  it and my spoon is in it too. Daddys mug is big and my cup is little. There
  are two bananas, one is all brown and yucky and the other one is good. The
  milk is there in the bottle.
requests:
  - text: the good banana
    targets: [banana-2]
  - text: a banana
    targets: [banana-1, banana-2]
  - text: Daddy's mug
    targets: [mug-1]
  - text: the spoon
    targets: [spoon-1]
  - text: the bunny bowl
    targets: [bowl-1]
objects:
  - id: bowl-1
    category: bowl
    position: [0.0, 0.20, 0.04]
    pattern: bunny
    contents: cereal
  - id: spoon-1
    category: spoon
    position: [0.02, 0.20, 0.05]
    in: bowl-1
  - id: mug-1
    category: mug
    position: [0.30, 0.50, 0.06]
    size: 2
  - id: cup-1
    category: cup
    position: [0.15, 0.25, 0.04]
    size: 1
  - id: banana-1
    category: banana
    position: [-0.30, 0.45, 0.02]
    state: brown
  - id: banana-2
    category: banana
    position: [-0.22, 0.50, 0.02]
    state: good
  - id: bottle-1
    category: bottle
    position: [-0.05, 0.60, 0.12]
    contents: milk
