name: r7a-digits-baking
batch: "reading-r7a"
style: "digits"
description: >
  Baking day, so everything's out on the counter: a dozen eggs in the carton, 2 bags of flour (1 plain, 1 self-raising), 3 wooden spoons, a couple of lemons and 1 measuring jug.
  The eggs are all brown apart from 1 white one in the corner of the carton.
requests:
  - text: crack me an egg, any of them
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10, egg-11, egg-12]
  - text: the white egg
    targets: [egg-12]
  - text: a brown egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10, egg-11]
  - text: the self-raising flour
    targets: [bag-2]
  - text: pass me a wooden spoon
    targets: [spoon-1, spoon-2, spoon-3]
  - text: a lemon
    targets: [lemon-1, lemon-2]
objects:
  - id: carton-1
    category: carton
    contents: eggs
    position: [-0.30, 0.40, 0.03]
  - id: egg-1
    category: egg
    color: brown
    position: [-0.375, 0.375, 0.04]
    in: carton-1
  - id: egg-2
    category: egg
    color: brown
    position: [-0.325, 0.375, 0.04]
    in: carton-1
  - id: egg-3
    category: egg
    color: brown
    position: [-0.275, 0.375, 0.04]
    in: carton-1
  - id: egg-4
    category: egg
    color: brown
    position: [-0.225, 0.375, 0.04]
    in: carton-1
  - id: egg-5
    category: egg
    color: brown
    position: [-0.175, 0.375, 0.04]
    in: carton-1
  - id: egg-6
    category: egg
    color: brown
    position: [-0.125, 0.375, 0.04]
    in: carton-1
  - id: egg-7
    category: egg
    color: brown
    position: [-0.375, 0.425, 0.04]
    in: carton-1
  - id: egg-8
    category: egg
    color: brown
    position: [-0.325, 0.425, 0.04]
    in: carton-1
  - id: egg-9
    category: egg
    color: brown
    position: [-0.275, 0.425, 0.04]
    in: carton-1
  - id: egg-10
    category: egg
    color: brown
    position: [-0.225, 0.425, 0.04]
    in: carton-1
  - id: egg-11
    category: egg
    color: brown
    position: [-0.175, 0.425, 0.04]
    in: carton-1
  - id: egg-12
    category: egg
    color: white
    position: [-0.125, 0.425, 0.04]
    in: carton-1
  - id: bag-1
    category: bag
    contents: plain flour
    position: [0.05, 0.60, 0.12]
  - id: bag-2
    category: bag
    contents: self-raising flour
    position: [0.22, 0.60, 0.12]
  - id: spoon-1
    category: wooden spoon
    material: wooden
    position: [0.30, 0.15, 0.015]
  - id: spoon-2
    category: wooden spoon
    material: wooden
    position: [0.34, 0.16, 0.015]
  - id: spoon-3
    category: wooden spoon
    material: wooden
    position: [0.38, 0.15, 0.015]
  - id: lemon-1
    category: lemon
    position: [-0.05, 0.15, 0.03]
  - id: lemon-2
    category: lemon
    position: [0.02, 0.17, 0.03]
  - id: jug-1
    category: jug
    kind: measuring
    position: [0.45, 0.45, 0.08]
