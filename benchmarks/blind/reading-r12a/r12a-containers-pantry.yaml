name: r12a-containers-pantry
batch: "reading-r12a"
style: "containers"
description: >
  On the kitchen table: a jar of honey, a glass jar of rice, two tins of
  tomatoes and a fruit bowl with three apples and a banana in it. There's a
  saucepan with its lid on and two eggs inside, not cooked yet. Also a paper
  bag of mushrooms at the front.
requests:
  - text: the honey please
    targets: [jar-1]
  - text: an apple
    targets: [apple-1, apple-2, apple-3]
  - text: a tin of tomatoes
    targets: [tin-1, tin-2]
  - text: can I have an egg
    targets: [egg-1, egg-2]
  - text: the mushrooms
    targets: [bag-1]
  - text: pass me a jar
    targets: [jar-1, jar-2]
objects:
  - id: jar-1
    category: jar
    position: [-0.45, 0.55, 0.06]
    contents: honey
  - id: jar-2
    category: jar
    position: [-0.35, 0.55, 0.08]
    material: glass
    contents: rice
  - id: tin-1
    category: tin
    position: [-0.2, 0.6, 0.055]
    contents: tomatoes
  - id: tin-2
    category: tin
    position: [-0.12, 0.6, 0.055]
    contents: tomatoes
  - id: bowl-1
    category: fruit bowl
    position: [0.1, 0.45, 0.05]
  - id: apple-1
    category: apple
    position: [0.07, 0.44, 0.06]
    in: bowl-1
  - id: apple-2
    category: apple
    position: [0.12, 0.43, 0.06]
    in: bowl-1
  - id: apple-3
    category: apple
    position: [0.1, 0.48, 0.06]
    in: bowl-1
  - id: banana-1
    category: banana
    position: [0.1, 0.45, 0.09]
    in: bowl-1
  - id: saucepan-1
    category: saucepan
    position: [0.4, 0.45, 0.07]
  - id: lid-1
    category: lid
    position: [0.4, 0.45, 0.14]
    rests_on: saucepan-1
  - id: egg-1
    category: egg
    position: [0.38, 0.45, 0.03]
    in: saucepan-1
    state: uncooked
  - id: egg-2
    category: egg
    position: [0.42, 0.45, 0.03]
    in: saucepan-1
    state: uncooked
  - id: bag-1
    category: bag
    position: [0.0, 0.12, 0.05]
    material: paper
    contents: mushrooms
