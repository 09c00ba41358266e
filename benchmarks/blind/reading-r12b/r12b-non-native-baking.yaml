name: r12b-non-native-baking
batch: "reading-r12b"
style: "non-native"
description: >
  On the kitchen table I prepare for make a cake. There is three eggs in the
  egg box and one egg is outside of box, it is broken, sorry for this. Also
  there is bottle of milk, is almost empty. Near to the milk I put the flour, in
  paper bag. The whisk is from metal, and bowl for mixing is glass. There are
  also two forks, one of them is dirty.
requests:
  - text: an egg that is not broken
    targets: [egg-1, egg-2, egg-3]
  - text: the broken egg
    targets: [egg-4]
  - text: the flour please
    targets: [bag-1]
  - text: a clean fork
    targets: [fork-2]
  - text: can you give me the milk
    targets: [bottle-1]
  - text: the mixing bowl
    targets: [bowl-1]
objects:
  - id: box-1
    category: egg box
    position: [-0.3, 0.35, 0.03]
  - id: egg-1
    category: egg
    position: [-0.34, 0.35, 0.04]
    in: box-1
  - id: egg-2
    category: egg
    position: [-0.3, 0.35, 0.04]
    in: box-1
  - id: egg-3
    category: egg
    position: [-0.26, 0.35, 0.04]
    in: box-1
  - id: egg-4
    category: egg
    position: [-0.18, 0.25, 0.02]
    state: broken
  - id: bottle-1
    category: bottle
    position: [0.2, 0.5, 0.12]
    contents: milk
    state: almost empty
  - id: bag-1
    category: bag
    position: [0.32, 0.5, 0.1]
    contents: flour
    material: paper
  - id: whisk-1
    category: whisk
    position: [0.1, 0.2, 0.02]
    material: metal
  - id: bowl-1
    category: bowl
    position: [0.0, 0.4, 0.06]
    kind: mixing
    material: glass
  - id: fork-1
    category: fork
    position: [0.3, 0.15, 0.005]
    state: dirty
  - id: fork-2
    category: fork
    position: [0.35, 0.17, 0.005]
