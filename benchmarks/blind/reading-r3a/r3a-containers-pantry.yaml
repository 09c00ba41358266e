name: "r3a-containers-pantry"
style: "containers"
batch: "reading-r3a"
description: >
  Just unpacked the shopping onto the kitchen table. On the left there's a jar
  of honey and a jar of peanut butter with its lid off - the lid is lying next
  to it. In the middle a bowl with three apples in it, on the right a wicker
  basket holding two loaves of bread, and a tin of tomatoes right at the front.
requests:
  - text: "the honey"
    targets: ["jar-1"]
  - text: "could you pass me an apple"
    targets: ["apple-1", "apple-2", "apple-3"]
  - text: "some bread"
    targets: ["loaf-1", "loaf-2"]
  - text: "the lid for the peanut butter"
    targets: ["lid-1"]
  - text: "the tomatoes"
    targets: ["tin-1"]
objects:
  - id: "jar-1"
    category: "jar"
    position: [-0.450, 0.550, 0.060]
    contents: "honey"
  - id: "jar-2"
    category: "jar"
    position: [-0.280, 0.550, 0.060]
    contents: "peanut butter"
  - id: "lid-1"
    category: "lid"
    position: [-0.180, 0.550, 0.010]
  - id: "bowl-1"
    category: "bowl"
    position: [0.050, 0.400, 0.040]
  - id: "apple-1"
    category: "apple"
    position: [0.020, 0.390, 0.050]
    in: "bowl-1"
  - id: "apple-2"
    category: "apple"
    position: [0.080, 0.390, 0.050]
    in: "bowl-1"
  - id: "apple-3"
    category: "apple"
    position: [0.050, 0.430, 0.050]
    in: "bowl-1"
  - id: "basket-1"
    category: "basket"
    position: [0.350, 0.550, 0.080]
    material: "wicker"
  - id: "loaf-1"
    category: "loaf"
    position: [0.320, 0.550, 0.090]
    in: "basket-1"
    kind: "bread"
  - id: "loaf-2"
    category: "loaf"
    position: [0.380, 0.550, 0.090]
    in: "basket-1"
    kind: "bread"
  - id: "tin-1"
    category: "tin"
    position: [0.000, 0.150, 0.050]
    contents: "tomatoes"
