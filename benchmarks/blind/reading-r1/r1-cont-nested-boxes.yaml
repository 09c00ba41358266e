name: r1-cont-nested-boxes
batch: reading-r1
style: containers
description: "A big wooden box sits in the middle of the desk. Inside it is a smaller box, and inside that is a ring. To the right of the big box stands a glass jar with a lid sitting on top of it; there are four marbles in the jar."
requests:
  - text: "the ring"
    targets: ["ring-1"]
  - text: "a marble"
    targets: ["marble-1", "marble-2", "marble-3", "marble-4"]
  - text: "the small box"
    targets: ["box-small"]
  - text: "the lid"
    targets: ["lid-1"]
objects:
  - {id: "box-big", category: "box", position: [0.0, 0.45, 0.06], material: "wood", size: 2}
  - {id: "box-small", category: "box", position: [0.0, 0.45, 0.04], in: "box-big", size: 1}
  - {id: "ring-1", category: "ring", position: [0.0, 0.45, 0.03], in: "box-small"}
  - {id: "jar-1", category: "jar", position: [0.25, 0.45, 0.06], material: "glass"}
  - {id: "lid-1", category: "lid", position: [0.25, 0.45, 0.125], rests_on: "jar-1"}
  - {id: "marble-1", category: "marble", position: [0.24, 0.44, 0.01], in: "jar-1"}
  - {id: "marble-2", category: "marble", position: [0.26, 0.44, 0.01], in: "jar-1"}
  - {id: "marble-3", category: "marble", position: [0.24, 0.46, 0.01], in: "jar-1"}
  - {id: "marble-4", category: "marble", position: [0.26, 0.46, 0.01], in: "jar-1"}
