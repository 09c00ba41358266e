name: r1-stack-two-towers
batch: reading-r1
style: stacks-piles
description: "Two towers of blocks on the play table. Left tower, from the bottom up: red, white, red, blue. Right tower, from the bottom up: green, green, yellow. A small wooden ball sits between the towers."
requests:
  - text: "the blue block"
    targets: ["block-l4"]
  - text: "a green block"
    targets: ["block-r1", "block-r2"]
  - text: "the top block of the right tower"
    targets: ["block-r3"]
  - text: "the white block"
    targets: ["block-l2"]
objects:
  - {id: "block-l1", category: "block", position: [-0.15, 0.4, 0.025], color: "red"}
  - {id: "block-l2", category: "block", position: [-0.15, 0.4, 0.075], rests_on: "block-l1", color: "white"}
  - {id: "block-l3", category: "block", position: [-0.15, 0.4, 0.125], rests_on: "block-l2", color: "red"}
  - {id: "block-l4", category: "block", position: [-0.15, 0.4, 0.175], rests_on: "block-l3", color: "blue"}
  - {id: "block-r1", category: "block", position: [0.15, 0.4, 0.025], color: "green"}
  - {id: "block-r2", category: "block", position: [0.15, 0.4, 0.075], rests_on: "block-r1", color: "green"}
  - {id: "block-r3", category: "block", position: [0.15, 0.4, 0.125], rests_on: "block-r2", color: "yellow"}
  - {id: "ball-1", category: "ball", position: [0.0, 0.4, 0.02], material: "wood"}
