name: r13a-digits-baking
batch: "reading-r13a"
style: "digits"
description: >
  Counter by the oven: 1 egg carton with 12 eggs in it (10 white, 2 brown), 3
  lemons, a couple of limes, 2 mixing bowls - 1 glass, 1 steel - a pair of
  wooden spoons and a 1 kg bag of sugar.
requests:
  - text: "a brown egg"
    targets: [egg-11, egg-12]
  - text: "grab me an egg"
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10, egg-11, egg-12]
  - text: "a lime"
    targets: [lime-1, lime-2]
  - text: "the glass bowl"
    targets: [bowl-1]
  - text: "sugar"
    targets: [bag-1]
  - text: "one of the wooden spoons"
    targets: [spoon-1, spoon-2]
objects:
  - id: carton-1
    category: egg carton
    position: [-0.30, 0.40, 0.03]
  - id: egg-1
    category: egg
    position: [-0.4, 0.38, 0.04]
    in: carton-1
    color: white
  - id: egg-2
    category: egg
    position: [-0.36, 0.38, 0.04]
    in: carton-1
    color: white
  - id: egg-3
    category: egg
    position: [-0.32, 0.38, 0.04]
    in: carton-1
    color: white
  - id: egg-4
    category: egg
    position: [-0.28, 0.38, 0.04]
    in: carton-1
    color: white
  - id: egg-5
    category: egg
    position: [-0.24, 0.38, 0.04]
    in: carton-1
    color: white
  - id: egg-6
    category: egg
    position: [-0.2, 0.38, 0.04]
    in: carton-1
    color: white
  - id: egg-7
    category: egg
    position: [-0.4, 0.42, 0.04]
    in: carton-1
    color: white
  - id: egg-8
    category: egg
    position: [-0.36, 0.42, 0.04]
    in: carton-1
    color: white
  - id: egg-9
    category: egg
    position: [-0.32, 0.42, 0.04]
    in: carton-1
    color: white
  - id: egg-10
    category: egg
    position: [-0.28, 0.42, 0.04]
    in: carton-1
    color: white
  - id: egg-11
    category: egg
    position: [-0.24, 0.42, 0.04]
    in: carton-1
    color: brown
  - id: egg-12
    category: egg
    position: [-0.2, 0.42, 0.04]
    in: carton-1
    color: brown
  - id: lemon-1
    category: lemon
    position: [0.05, 0.25, 0.03]
  - id: lemon-2
    category: lemon
    position: [0.11, 0.26, 0.03]
  - id: lemon-3
    category: lemon
    position: [0.08, 0.31, 0.03]
  - id: lime-1
    category: lime
    position: [0.20, 0.25, 0.025]
  - id: lime-2
    category: lime
    position: [0.25, 0.27, 0.025]
  - id: bowl-1
    category: mixing bowl
    position: [0.10, 0.60, 0.06]
    material: glass
  - id: bowl-2
    category: mixing bowl
    position: [0.35, 0.60, 0.06]
    material: steel
  - id: spoon-1
    category: spoon
    position: [0.40, 0.20, 0.01]
    material: wooden
  - id: spoon-2
    category: spoon
    position: [0.45, 0.21, 0.01]
    material: wooden
  - id: bag-1
    category: bag
    position: [-0.45, 0.15, 0.07]
    contents: sugar
    weight: "1 kg"
