name: "r3a-containers-nested"
style: "containers"
batch: "reading-r3a"
description: >
  On the bedroom table: a shoebox, open, no lid. Inside it sits a small wooden
  jewellery box, and inside that is a silver ring. Next to the shoebox, on the
  right, a glass jar of marbles with a cork stuck in the top. At the front, a
  mug with three paintbrushes standing in it.
requests:
  - text: "the ring"
    targets: ["ring-1"]
  - text: "the jewellery box"
    targets: ["jbox-1"]
  - text: "one of the paintbrushes"
    targets: ["brush-1", "brush-2", "brush-3"]
  - text: "the marbles"
    targets: ["jar-1"]
  - text: "the cork"
    targets: ["cork-1"]
objects:
  - id: "shoebox-1"
    category: "shoebox"
    position: [-0.200, 0.550, 0.060]
    state: "open"
  - id: "jbox-1"
    category: "jewellery box"
    position: [-0.200, 0.550, 0.040]
    in: "shoebox-1"
    material: "wooden"
  - id: "ring-1"
    category: "ring"
    position: [-0.200, 0.550, 0.045]
    in: "jbox-1"
    color: "silver"
  - id: "jar-1"
    category: "jar"
    position: [0.200, 0.550, 0.070]
    material: "glass"
    contents: "marbles"
  - id: "cork-1"
    category: "cork"
    position: [0.200, 0.550, 0.150]
    rests_on: "jar-1"
  - id: "mug-1"
    category: "mug"
    position: [0.000, 0.200, 0.050]
  - id: "brush-1"
    category: "paintbrush"
    position: [-0.010, 0.200, 0.120]
    in: "mug-1"
  - id: "brush-2"
    category: "paintbrush"
    position: [0.010, 0.200, 0.120]
    in: "mug-1"
  - id: "brush-3"
    category: "paintbrush"
    position: [0.000, 0.210, 0.120]
    in: "mug-1"
