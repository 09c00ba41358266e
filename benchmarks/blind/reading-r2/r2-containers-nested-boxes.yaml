name: "r2-containers-nested-boxes"
batch: "reading-r2"
style: "containers"
description: "On the play table there's a big red box. Inside the red box is a smaller blue box, and inside the blue box is a tiny yellow box with a plastic ring in it. To the right of the red box sits a shoebox with its lid on, and inside the shoebox are two toy trains, a green one and a black one. In front of the shoebox there's a cup of crayons."
requests:
  - text: "the ring"
    targets: ["ring-1"]
  - text: "the blue box"
    targets: ["box-blue"]
  - text: "the smallest box"
    targets: ["box-yellow"]
  - text: "a train"
    targets: ["train-green", "train-black"]
objects:
  - id: "box-red"
    category: "box"
    position: [-0.2, 0.5, 0.08]
    color: "red"
    size: 3
  - id: "box-blue"
    category: "box"
    position: [-0.2, 0.5, 0.06]
    in: "box-red"
    color: "blue"
    size: 2
  - id: "box-yellow"
    category: "box"
    position: [-0.2, 0.5, 0.04]
    in: "box-blue"
    color: "yellow"
    size: 1
  - id: "ring-1"
    category: "ring"
    position: [-0.2, 0.5, 0.03]
    in: "box-yellow"
    material: "plastic"
  - id: "shoebox-1"
    category: "shoebox"
    position: [0.2, 0.5, 0.06]
  - id: "lid-1"
    category: "lid"
    position: [0.2, 0.5, 0.125]
    rests_on: "shoebox-1"
  - id: "train-green"
    category: "toy train"
    position: [0.15, 0.5, 0.03]
    in: "shoebox-1"
    color: "green"
  - id: "train-black"
    category: "toy train"
    position: [0.25, 0.5, 0.03]
    in: "shoebox-1"
    color: "black"
  - id: "cup-1"
    category: "cup"
    position: [0.2, 0.3, 0.05]
    contents: "crayon"
