name: "r3a-child-breakfast"
style: "child"
batch: "reading-r3a"
description: >
  i had cereal for breakfast. my bowl is still on the table and it got milk in
  it still. my spoon is in the bowl. mummys coffee cup is there and daddys cup.
  daddys is the big one. mummys has lipstick on it. theres 2 bananas and a
  apple. i dont like bananas
requests:
  - text: "daddy's cup"
    targets: ["cup-2"]
  - text: "the spoon"
    targets: ["spoon-1"]
  - text: "something to eat"
    targets: ["banana-1", "banana-2", "apple-1"]
  - text: "the cup with lipstick on"
    targets: ["cup-1"]
  - text: "the cereal box"
    targets: []
objects:
  - id: "bowl-1"
    category: "bowl"
    position: [0.00, 0.25, 0.04]
    contents: "milk"
  - id: "spoon-1"
    category: "spoon"
    position: [0.02, 0.25, 0.05]
    in: "bowl-1"
  - id: "cup-1"
    category: "cup"
    position: [-0.30, 0.50, 0.05]
    size: 1
  - id: "cup-2"
    category: "cup"
    position: [0.30, 0.50, 0.06]
    size: 2
  - id: "banana-1"
    category: "banana"
    position: [-0.05, 0.65, 0.02]
  - id: "banana-2"
    category: "banana"
    position: [0.05, 0.65, 0.02]
  - id: "apple-1"
    category: "apple"
    position: [0.22, 0.30, 0.04]
