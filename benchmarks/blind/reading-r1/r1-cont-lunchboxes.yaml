name: r1-cont-lunchboxes
batch: reading-r1
style: containers
description: "Two lunchboxes on the table. The blue one is open and has a sandwich and an apple inside. The red one is closed and has a banana in it. A bottle of juice stands between them."
requests:
  - text: "the sandwich"
    targets: ["sandwich-1"]
  - text: "the banana"
    targets: ["banana-1"]
  - text: "the red lunchbox"
    targets: ["lb-red"]
  - text: "something to drink"
    targets: ["bottle-1"]
objects:
  - {id: "lb-blue", category: "lunchbox", position: [-0.2, 0.4, 0.04], color: "blue", state: "open"}
  - {id: "sandwich-1", category: "sandwich", position: [-0.23, 0.4, 0.03], in: "lb-blue"}
  - {id: "apple-1", category: "apple", position: [-0.16, 0.4, 0.04], in: "lb-blue"}
  - {id: "lb-red", category: "lunchbox", position: [0.2, 0.4, 0.04], color: "red", state: "closed"}
  - {id: "banana-1", category: "banana", position: [0.2, 0.4, 0.03], in: "lb-red"}
  - {id: "bottle-1", category: "bottle", position: [0.0, 0.4, 0.1], contents: "juice"}
