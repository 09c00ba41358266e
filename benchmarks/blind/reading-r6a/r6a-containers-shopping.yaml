name: r6a-containers-shopping
batch: "reading-r6a"
style: "containers"
description: >
  The shopping's been dumped on the kitchen table. There's a jar of honey, two tins of tomatoes,
  and a paper bag with four apples in it. The box of eggs is still shut. The little saucepan from
  last night is there too with its lid on, there's leftover rice in it. And someone has left a mug
  with three used teabags in it, lovely.
requests:
  - text: "the honey"
    targets: [jar-1]
  - text: "a tin of tomatoes"
    targets: [tin-1, tin-2]
  - text: "an apple"
    targets: [apple-1, apple-2, apple-3, apple-4]
  - text: "the rice"
    targets: [pan-1]
  - text: "one of those teabags so I can bin it"
    targets: [teabag-1, teabag-2, teabag-3]
  - text: "the eggs"
    targets: [box-1]
objects:
  - id: jar-1
    category: jar
    position: [-0.35, 0.5, 0.06]
    contents: honey
  - id: tin-1
    category: tin
    position: [-0.15, 0.5, 0.055]
    contents: tomatoes
  - id: tin-2
    category: tin
    position: [-0.07, 0.5, 0.055]
    contents: tomatoes
  - id: bag-1
    category: bag
    position: [0.2, 0.55, 0.12]
    material: paper
  - id: apple-1
    category: apple
    position: [0.18, 0.54, 0.04]
    in: bag-1
  - id: apple-2
    category: apple
    position: [0.22, 0.56, 0.04]
    in: bag-1
  - id: apple-3
    category: apple
    position: [0.19, 0.57, 0.11]
    in: bag-1
  - id: apple-4
    category: apple
    position: [0.21, 0.53, 0.11]
    in: bag-1
  - id: box-1
    category: box
    position: [0.4, 0.3, 0.035]
    contents: eggs
    state: shut
  - id: pan-1
    category: saucepan
    position: [0.0, 0.25, 0.05]
    size: little
    contents: rice
  - id: lid-1
    category: lid
    position: [0.0, 0.25, 0.1]
    rests_on: pan-1
  - id: mug-1
    category: mug
    position: [-0.35, 0.2, 0.05]
  - id: teabag-1
    category: teabag
    position: [-0.36, 0.2, 0.03]
    in: mug-1
    state: used
  - id: teabag-2
    category: teabag
    position: [-0.34, 0.21, 0.03]
    in: mug-1
    state: used
  - id: teabag-3
    category: teabag
    position: [-0.35, 0.19, 0.05]
    in: mug-1
    state: used
