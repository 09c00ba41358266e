name: r13a-containers-pantry
batch: "reading-r13a"
style: "containers"
description: >
  On the kitchen table there's a jar of honey and a biscuit tin with the lid on.
  A brown paper bag has two onions in it. There's a big glass bowl, and sitting
  inside it a smaller bowl holding four cherries. The saucepan at the back has
  its lid on, with three boiled eggs inside. And a mug with a teabag still in it.
requests:
  - text: "an onion"
    targets: [onion-1, onion-2]
  - text: "a cherry"
    targets: [cherry-1, cherry-2, cherry-3, cherry-4]
  - text: "one of the boiled eggs"
    targets: [egg-1, egg-2, egg-3]
  - text: "the honey"
    targets: [jar-1]
  - text: "the little bowl"
    targets: [bowl-2]
  - text: "the teabag"
    targets: [teabag-1]
  - text: "the biscuits"
    targets: [tin-1]
objects:
  - id: jar-1
    category: jar
    position: [-0.45, 0.30, 0.06]
    contents: honey
  - id: tin-1
    category: tin
    position: [-0.25, 0.45, 0.05]
    contents: biscuits
    state: closed
  - id: bag-1
    category: bag
    position: [0.40, 0.25, 0.08]
    material: paper
    color: brown
  - id: onion-1
    category: onion
    position: [0.39, 0.25, 0.05]
    in: bag-1
  - id: onion-2
    category: onion
    position: [0.42, 0.26, 0.05]
    in: bag-1
  - id: bowl-1
    category: bowl
    position: [0.00, 0.30, 0.06]
    material: glass
    size: 2
  - id: bowl-2
    category: bowl
    position: [0.00, 0.30, 0.07]
    in: bowl-1
    size: 1
  - id: cherry-1
    category: cherry
    position: [-0.01, 0.30, 0.08]
    in: bowl-2
  - id: cherry-2
    category: cherry
    position: [0.01, 0.30, 0.08]
    in: bowl-2
  - id: cherry-3
    category: cherry
    position: [0.00, 0.29, 0.08]
    in: bowl-2
  - id: cherry-4
    category: cherry
    position: [0.00, 0.31, 0.08]
    in: bowl-2
  - id: pot-1
    category: saucepan
    position: [0.10, 0.65, 0.07]
  - id: lid-1
    category: lid
    position: [0.10, 0.65, 0.145]
    rests_on: pot-1
  - id: egg-1
    category: egg
    position: [0.08, 0.65, 0.03]
    in: pot-1
    state: boiled
  - id: egg-2
    category: egg
    position: [0.12, 0.65, 0.03]
    in: pot-1
    state: boiled
  - id: egg-3
    category: egg
    position: [0.10, 0.67, 0.03]
    in: pot-1
    state: boiled
  - id: mug-1
    category: mug
    position: [0.30, 0.50, 0.05]
  - id: teabag-1
    category: teabag
    position: [0.30, 0.50, 0.04]
    in: mug-1
