name: r1-child-crayons
batch: reading-r1
style: child
description: "this is my drawing table. there is my paper and on my paper there is a red crayon and a green crayon. and my crayon box is there too, it is open, it is next to my paper. and the scissors is behind the paper. they are the kid scissors not the big ones."
requests:
  - text: "the red crayon"
    targets: ["crayon-red"]
  - text: "a crayon"
    targets: ["crayon-red", "crayon-green"]
  - text: "the scissors"
    targets: ["scissors-1"]
  - text: "the crayon box"
    targets: ["box-1"]
objects:
  - {id: "paper-1", category: "paper", position: [0.0, 0.35, 0.001]}
  - {id: "crayon-red", category: "crayon", position: [-0.04, 0.35, 0.006], rests_on: "paper-1", color: "red"}
  - {id: "crayon-green", category: "crayon", position: [0.04, 0.35, 0.006], rests_on: "paper-1", color: "green"}
  - {id: "box-1", category: "crayon box", position: [0.25, 0.35, 0.02], state: "open"}
  - {id: "scissors-1", category: "scissors", position: [0.0, 0.55, 0.01], kind: "kid"}
