name: r7b-digits-baking
batch: "reading-r7b"
style: "digits"
description: >
  Baking day on the kitchen table: a carton with half a dozen eggs, 2 bags of
  flour (1 white, 1 wholemeal), a pair of oven gloves, 3 wooden spoons and a
  couple of mixing bowls. The bigger bowl is glass, the smaller one metal.
  Also 1 block of butter sitting on a saucer.
requests:
  - text: an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6]
  - text: the wholemeal flour
    targets: [bag-2]
  - text: the bigger bowl
    targets: [bowl-1]
  - text: a wooden spoon
    targets: [spoon-1, spoon-2, spoon-3]
  - text: the butter
    targets: [butter-1]
  - text: an oven glove
    targets: [glove-1, glove-2]
objects:
  - id: carton-1
    category: carton
    position: [-0.35, 0.30, 0.03]
  - id: egg-1
    category: egg
    position: [-0.41, 0.28, 0.04]
    in: carton-1
  - id: egg-2
    category: egg
    position: [-0.37, 0.28, 0.04]
    in: carton-1
  - id: egg-3
    category: egg
    position: [-0.33, 0.28, 0.04]
    in: carton-1
  - id: egg-4
    category: egg
    position: [-0.41, 0.32, 0.04]
    in: carton-1
  - id: egg-5
    category: egg
    position: [-0.37, 0.32, 0.04]
    in: carton-1
  - id: egg-6
    category: egg
    position: [-0.33, 0.32, 0.04]
    in: carton-1
  - id: bag-1
    category: bag
    position: [-0.10, 0.60, 0.10]
    contents: flour
    kind: white
  - id: bag-2
    category: bag
    position: [0.05, 0.60, 0.10]
    contents: flour
    kind: wholemeal
  - id: glove-1
    category: oven glove
    position: [0.45, 0.20, 0.01]
  - id: glove-2
    category: oven glove
    position: [0.50, 0.30, 0.01]
  - id: spoon-1
    category: spoon
    position: [0.10, 0.12, 0.01]
    material: wooden
  - id: spoon-2
    category: spoon
    position: [0.15, 0.12, 0.01]
    material: wooden
  - id: spoon-3
    category: spoon
    position: [0.20, 0.12, 0.01]
    material: wooden
  - id: bowl-1
    category: mixing bowl
    position: [0.30, 0.55, 0.07]
    size: 2
    material: glass
  - id: bowl-2
    category: mixing bowl
    position: [0.50, 0.60, 0.05]
    size: 1
    material: metal
  - id: saucer-1
    category: saucer
    position: [-0.10, 0.25, 0.01]
  - id: butter-1
    category: butter
    position: [-0.10, 0.25, 0.035]
    rests_on: saucer-1
    kind: block
