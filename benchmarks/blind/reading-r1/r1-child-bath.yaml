name: r1-child-bath
batch: reading-r1
style: child
description: "this is the bath shelf. my duck is here, he is yellow. and my boat. the boat is in front of the duck. mommy's shampoo is big and my shampoo is little and it has a fish on it."
requests:
  - text: "the duck"
    targets: ["duck-1"]
  - text: "the small shampoo"
    targets: ["bottle-small"]
  - text: "a shampoo bottle"
    targets: ["bottle-big", "bottle-small"]
  - text: "the boat"
    targets: ["boat-1"]
objects:
  - {id: "duck-1", category: "duck", position: [0.0, 0.45, 0.04], color: "yellow"}
  - {id: "boat-1", category: "boat", position: [0.0, 0.3, 0.03]}
  - {id: "bottle-big", category: "bottle", position: [-0.25, 0.45, 0.1], contents: "shampoo", size: 2}
  - {id: "bottle-small", category: "bottle", position: [0.25, 0.45, 0.06], contents: "shampoo", size: 1, pattern: "fish"}
