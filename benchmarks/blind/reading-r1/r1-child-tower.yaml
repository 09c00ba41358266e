name: r1-child-tower
batch: reading-r1
style: child
description: "I made a tower!! It is a red block and then a blue block and then the yellow block is on the top. And next to the tower there is my ball. The ball is blue like the blue block. Don't knock my tower."
requests:
  - text: "the top block"
    targets: ["block-yellow"]
  - text: "the ball"
    targets: ["ball-1"]
  - text: "something blue"
    targets: ["block-blue", "ball-1"]
  - text: "the red block"
    targets: ["block-red"]
objects:
  - {id: "block-red", category: "block", position: [0.0, 0.4, 0.025], color: "red"}
  - {id: "block-blue", category: "block", position: [0.0, 0.4, 0.075], rests_on: "block-red", color: "blue"}
  - {id: "block-yellow", category: "block", position: [0.0, 0.4, 0.125], rests_on: "block-blue", color: "yellow"}
  - {id: "ball-1", category: "ball", position: [0.15, 0.4, 0.04], color: "blue"}
