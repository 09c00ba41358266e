name: r10a-containers-pantry
batch: "reading-r10a"
style: "containers"
description: >
  I'm clearing the pantry shelf, so it's all on the kitchen table for now: a jar of honey, a
  tin of tomatoes and two tins of chickpeas, the fruit bowl with three apples and a banana
  in it, the rice pot with its lid on, a paper bag with two onions inside, and a big glass
  jar of pasta.
requests:
  - text: the honey
    targets: [jar-1]
  - text: a tin of chickpeas
    targets: [tin-2, tin-3]
  - text: hand me a tin
    targets: [tin-1, tin-2, tin-3]
  - text: an apple
    targets: [apple-1, apple-2, apple-3]
  - text: the rice
    targets: [pot-1]
  - text: one of the onions
    targets: [onion-1, onion-2]
  - text: the banana
    targets: [banana-1]
objects:
  - id: jar-1
    category: jar
    position: [-0.45, 0.3, 0.05]
    contents: honey
  - id: tin-1
    category: tin
    position: [-0.3, 0.3, 0.05]
    contents: tomatoes
  - id: tin-2
    category: tin
    position: [-0.22, 0.3, 0.05]
    contents: chickpeas
  - id: tin-3
    category: tin
    position: [-0.14, 0.3, 0.05]
    contents: chickpeas
  - id: bowl-1
    category: fruit bowl
    position: [0.05, 0.5, 0.05]
  - id: apple-1
    category: apple
    position: [0.01, 0.48, 0.06]
    in: bowl-1
  - id: apple-2
    category: apple
    position: [0.09, 0.48, 0.06]
    in: bowl-1
  - id: apple-3
    category: apple
    position: [0.05, 0.54, 0.06]
    in: bowl-1
  - id: banana-1
    category: banana
    position: [0.05, 0.5, 0.1]
    in: bowl-1
  - id: pot-1
    category: pot
    position: [0.35, 0.55, 0.08]
    contents: rice
  - id: lid-1
    category: lid
    position: [0.35, 0.55, 0.16]
    rests_on: pot-1
  - id: bag-1
    category: bag
    position: [0.35, 0.22, 0.08]
    material: paper
  - id: onion-1
    category: onion
    position: [0.33, 0.22, 0.04]
    in: bag-1
  - id: onion-2
    category: onion
    position: [0.37, 0.22, 0.04]
    in: bag-1
  - id: jar-2
    category: jar
    position: [-0.2, 0.65, 0.12]
    material: glass
    contents: pasta
