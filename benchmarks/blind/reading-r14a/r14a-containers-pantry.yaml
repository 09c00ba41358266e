name: r14a-containers-pantry
batch: "reading-r14a"
style: "containers"
description: >
  Unpacking the shopping onto the kitchen table. There's a jar of honey, two
  tins of tomatoes and a tin of beans at the back. A wooden bowl in the
  middle with three apples and a banana in it. On the right, a saucepan with
  its lid on - last night's rice is still in there. A paper bag holding two
  onions, and a box of tea bags at the front.
requests:
  - text: a tin of tomatoes
    targets: [tin-1, tin-2]
  - text: pass me a tin
    targets: [tin-1, tin-2, tin-3]
  - text: an apple
    targets: [apple-1, apple-2, apple-3]
  - text: the leftover rice
    targets: [pan-1]
  - text: an onion
    targets: [onion-1, onion-2]
  - text: the honey
    targets: [jar-1]
  - text: the tea
    targets: [box-1]
objects:
  - id: jar-1
    category: jar
    position: [-0.35, 0.60, 0.06]
    contents: honey
  - id: tin-1
    category: tin
    position: [-0.15, 0.62, 0.06]
    contents: tomatoes
  - id: tin-2
    category: tin
    position: [-0.05, 0.62, 0.06]
    contents: tomatoes
  - id: tin-3
    category: tin
    position: [0.05, 0.62, 0.06]
    contents: beans
  - id: bowl-1
    category: bowl
    position: [0.0, 0.35, 0.05]
    material: wooden
  - id: apple-1
    category: apple
    position: [-0.04, 0.33, 0.04]
    in: bowl-1
  - id: apple-2
    category: apple
    position: [0.04, 0.33, 0.04]
    in: bowl-1
  - id: apple-3
    category: apple
    position: [0.0, 0.39, 0.04]
    in: bowl-1
  - id: banana-1
    category: banana
    position: [0.0, 0.35, 0.08]
    in: bowl-1
  - id: pan-1
    category: saucepan
    position: [0.40, 0.40, 0.06]
    contents: rice
  - id: lid-1
    category: lid
    position: [0.40, 0.40, 0.125]
    rests_on: pan-1
  - id: bag-1
    category: paper bag
    position: [-0.35, 0.30, 0.08]
  - id: onion-1
    category: onion
    position: [-0.36, 0.30, 0.03]
    in: bag-1
  - id: onion-2
    category: onion
    position: [-0.34, 0.31, 0.03]
    in: bag-1
  - id: box-1
    category: box
    position: [0.10, 0.12, 0.04]
    contents: tea bags
