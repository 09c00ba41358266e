name: r11a-containers-kitchen
batch: "reading-r11a"
style: "containers"
description: >
  On the kitchen counter there's a stockpot with its lid on, and inside it are four
  potatoes waiting to be peeled. Then a jar of honey, a jar of strawberry jam, and an
  empty jar with no lid. The fruit bowl has two apples and a banana in it. There's also
  a paper bag of flour, folded over at the top, and an unopened tin of chickpeas.
requests:
  - text: "a potato"
    targets: [potato-1, potato-2, potato-3, potato-4]
  - text: "the honey"
    targets: [jar-1]
  - text: "a jar"
    targets: [jar-1, jar-2, jar-3]
  - text: "the empty jar"
    targets: [jar-3]
  - text: "an apple"
    targets: [apple-1, apple-2]
  - text: "the chickpeas"
    targets: [tin-1]
  - text: "the flour"
    targets: [bag-1]
objects:
  - id: pot-1
    category: pot
    position: [-0.35, 0.5, 0.1]
    kind: stockpot
  - id: lid-1
    category: lid
    position: [-0.35, 0.5, 0.205]
    rests_on: pot-1
  - id: potato-1
    category: potato
    position: [-0.38, 0.48, 0.04]
    in: pot-1
  - id: potato-2
    category: potato
    position: [-0.32, 0.48, 0.04]
    in: pot-1
  - id: potato-3
    category: potato
    position: [-0.35, 0.53, 0.04]
    in: pot-1
  - id: potato-4
    category: potato
    position: [-0.35, 0.5, 0.08]
    in: pot-1
  - id: jar-1
    category: jar
    position: [-0.05, 0.6, 0.06]
    contents: honey
  - id: jar-2
    category: jar
    position: [0.05, 0.6, 0.06]
    contents: strawberry jam
  - id: jar-3
    category: jar
    position: [0.15, 0.6, 0.06]
    state: empty
  - id: bowl-1
    category: bowl
    position: [0.35, 0.35, 0.05]
    kind: fruit
  - id: apple-1
    category: apple
    position: [0.32, 0.34, 0.07]
    in: bowl-1
  - id: apple-2
    category: apple
    position: [0.38, 0.36, 0.07]
    in: bowl-1
  - id: banana-1
    category: banana
    position: [0.35, 0.4, 0.08]
    in: bowl-1
  - id: bag-1
    category: bag
    position: [0.0, 0.25, 0.08]
    material: paper
    contents: flour
    state: folded
  - id: tin-1
    category: tin
    position: [0.2, 0.15, 0.05]
    contents: chickpeas
    state: unopened
