name: r7b-containers-pantry
batch: "reading-r7b"
style: "containers"
description: >
  On the kitchen table there's a wicker basket holding four potatoes and an
  onion. Beside it sits a saucepan with its lid on, and inside are two eggs
  waiting to be boiled. Then a jar of honey, a jar of peanut butter, and a
  paper bag with three apples in it, one green and two red. The sugar bowl is
  there too, with a teaspoon sticking out of it.
requests:
  - text: a red apple
    targets: [apple-2, apple-3]
  - text: an egg
    targets: [egg-1, egg-2]
  - text: the honey
    targets: [jar-1]
  - text: a potato
    targets: [potato-1, potato-2, potato-3, potato-4]
  - text: the teaspoon
    targets: [spoon-1]
  - text: the basket
    targets: [basket-1]
  - text: the green apple
    targets: [apple-1]
objects:
  - id: basket-1
    category: basket
    position: [-0.35, 0.45, 0.06]
    material: wicker
  - id: potato-1
    category: potato
    position: [-0.39, 0.43, 0.04]
    in: basket-1
  - id: potato-2
    category: potato
    position: [-0.33, 0.43, 0.04]
    in: basket-1
  - id: potato-3
    category: potato
    position: [-0.39, 0.48, 0.04]
    in: basket-1
  - id: potato-4
    category: potato
    position: [-0.33, 0.48, 0.04]
    in: basket-1
  - id: onion-1
    category: onion
    position: [-0.36, 0.46, 0.08]
    in: basket-1
  - id: saucepan-1
    category: saucepan
    position: [-0.05, 0.50, 0.07]
  - id: lid-1
    category: lid
    position: [-0.05, 0.50, 0.145]
    rests_on: saucepan-1
  - id: egg-1
    category: egg
    position: [-0.07, 0.50, 0.03]
    in: saucepan-1
  - id: egg-2
    category: egg
    position: [-0.03, 0.50, 0.03]
    in: saucepan-1
  - id: jar-1
    category: jar
    position: [0.20, 0.55, 0.06]
    contents: honey
  - id: jar-2
    category: jar
    position: [0.30, 0.55, 0.06]
    contents: peanut butter
  - id: bag-1
    category: bag
    position: [0.40, 0.30, 0.10]
    material: paper
  - id: apple-1
    category: apple
    position: [0.38, 0.30, 0.04]
    in: bag-1
    color: green
  - id: apple-2
    category: apple
    position: [0.42, 0.29, 0.04]
    in: bag-1
    color: red
  - id: apple-3
    category: apple
    position: [0.40, 0.32, 0.11]
    in: bag-1
    color: red
  - id: bowl-1
    category: sugar bowl
    position: [0.10, 0.25, 0.04]
    contents: sugar
  - id: spoon-1
    category: teaspoon
    position: [0.10, 0.25, 0.07]
    in: bowl-1
