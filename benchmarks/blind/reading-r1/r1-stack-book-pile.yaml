name: r1-stack-book-pile
batch: reading-r1
style: stacks-piles
description: "A pile of five books on the desk, from the bottom up: red, blue, blue, green, black. The red one at the bottom is the biggest. To the left of the pile is a mug; behind it, a desk lamp."
requests:
  - text: "the green book"
    targets: ["book-4"]
  - text: "a blue book"
    targets: ["book-2", "book-3"]
  - text: "the biggest book"
    targets: ["book-1"]
  - text: "the lamp"
    targets: ["lamp-1"]
objects:
  - {id: "book-1", category: "book", position: [0.1, 0.45, 0.02], color: "red", size: 2}
  - {id: "book-2", category: "book", position: [0.1, 0.45, 0.06], rests_on: "book-1", color: "blue", size: 1}
  - {id: "book-3", category: "book", position: [0.1, 0.45, 0.1], rests_on: "book-2", color: "blue", size: 1}
  - {id: "book-4", category: "book", position: [0.1, 0.45, 0.14], rests_on: "book-3", color: "green", size: 1}
  - {id: "book-5", category: "book", position: [0.1, 0.45, 0.18], rests_on: "book-4", color: "black", size: 1}
  - {id: "mug-1", category: "mug", position: [-0.15, 0.45, 0.05]}
  - {id: "lamp-1", category: "desk lamp", position: [-0.15, 0.65, 0.15]}
