name: r1-stack-towel-piles
batch: reading-r1
style: stacks-piles
description: "Two piles of towels on the bathroom shelf. The pile on the left, from the bottom up: white, white, grey. The pile on the right is smaller: two hand towels, pink at the bottom and blue on top. A bottle of bath oil stands between the piles."
requests:
  - text: "the blue hand towel"
    targets: ["htowel-2"]
  - text: "a white towel"
    targets: ["towel-1", "towel-2"]
  - text: "the pink one"
    targets: ["htowel-1"]
  - text: "the bath oil"
    targets: ["bottle-1"]
objects:
  - {id: "towel-1", category: "towel", position: [-0.2, 0.3, 0.02], color: "white"}
  - {id: "towel-2", category: "towel", position: [-0.2, 0.3, 0.06], rests_on: "towel-1", color: "white"}
  - {id: "towel-3", category: "towel", position: [-0.2, 0.3, 0.1], rests_on: "towel-2", color: "grey"}
  - {id: "htowel-1", category: "hand towel", position: [0.2, 0.3, 0.015], color: "pink"}
  - {id: "htowel-2", category: "hand towel", position: [0.2, 0.3, 0.045], rests_on: "htowel-1", color: "blue"}
  - {id: "bottle-1", category: "bottle", position: [0.0, 0.3, 0.08], contents: "bath oil"}
