name: r13b-containers-kitchen
batch: "reading-r13b"
style: "containers"
description: >
  On the kitchen table there's a jar of honey and a jar of peanut butter with the
  lid off, and two tins of tomatoes beside them. The fruit bowl in the middle has
  three apples and a banana in it. At the back is the saucepan with its lid on,
  there's leftover soup in it. And a paper bag from the bakery with two croissants
  inside.
requests:
  - text: pass the honey
    targets: [jar-1]
  - text: a tin of tomatoes
    targets: [tin-1, tin-2]
  - text: an apple
    targets: [apple-1, apple-2, apple-3]
  - text: the banana
    targets: [banana-1]
  - text: the soup
    targets: [pan-1]
  - text: could I have a croissant
    targets: [croissant-1, croissant-2]
  - text: the peanut butter
    targets: [jar-2]
objects:
  - id: jar-1
    category: jar
    position: [-0.45, 0.25, 0.06]
    contents: honey
  - id: jar-2
    category: jar
    position: [-0.35, 0.25, 0.06]
    contents: peanut butter
    lid: "off"
  - id: tin-1
    category: tin
    position: [-0.22, 0.22, 0.06]
    contents: tomatoes
  - id: tin-2
    category: tin
    position: [-0.14, 0.22, 0.06]
    contents: tomatoes
  - id: bowl-1
    category: fruit bowl
    position: [0.05, 0.40, 0.05]
  - id: apple-1
    category: apple
    position: [0.01, 0.38, 0.06]
    in: bowl-1
  - id: apple-2
    category: apple
    position: [0.08, 0.37, 0.06]
    in: bowl-1
  - id: apple-3
    category: apple
    position: [0.04, 0.43, 0.06]
    in: bowl-1
  - id: banana-1
    category: banana
    position: [0.09, 0.43, 0.08]
    in: bowl-1
  - id: pan-1
    category: saucepan
    position: [0.10, 0.70, 0.07]
    contents: soup
  - id: lid-1
    category: lid
    position: [0.10, 0.70, 0.14]
    rests_on: pan-1
  - id: bag-1
    category: bag
    position: [0.40, 0.25, 0.05]
    material: paper
  - id: croissant-1
    category: croissant
    position: [0.38, 0.25, 0.04]
    in: bag-1
  - id: croissant-2
    category: croissant
    position: [0.42, 0.25, 0.04]
    in: bag-1
