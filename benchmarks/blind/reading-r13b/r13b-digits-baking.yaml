name: r13b-digits-baking
batch: "reading-r13b"
style: "digits"
description: >
  Baking stuff is all out on the kitchen table: 12 eggs in the carton at the back,
  2 mixing bowls (1 large glass one, 1 small steel one), 3 wooden spoons, 1 rolling
  pin, a couple of lemons and a 500 g bag of flour.
requests:
  - text: can you get me an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10, egg-11, egg-12]
  - text: the big bowl
    targets: [bowl-1]
  - text: the steel bowl
    targets: [bowl-2]
  - text: a wooden spoon
    targets: [spoon-1, spoon-2, spoon-3]
  - text: a lemon
    targets: [lemon-1, lemon-2]
  - text: the flour
    targets: [bag-1]
  - text: pass the egg box
    targets: [carton-1]
objects:
  - id: carton-1
    category: egg carton
    position: [0.00, 0.65, 0.03]
  - id: egg-1
    category: egg
    position: [-0.10, 0.62, 0.04]
    in: carton-1
  - id: egg-2
    category: egg
    position: [-0.06, 0.62, 0.04]
    in: carton-1
  - id: egg-3
    category: egg
    position: [-0.02, 0.62, 0.04]
    in: carton-1
  - id: egg-4
    category: egg
    position: [0.02, 0.62, 0.04]
    in: carton-1
  - id: egg-5
    category: egg
    position: [0.06, 0.62, 0.04]
    in: carton-1
  - id: egg-6
    category: egg
    position: [0.10, 0.62, 0.04]
    in: carton-1
  - id: egg-7
    category: egg
    position: [-0.10, 0.68, 0.04]
    in: carton-1
  - id: egg-8
    category: egg
    position: [-0.06, 0.68, 0.04]
    in: carton-1
  - id: egg-9
    category: egg
    position: [-0.02, 0.68, 0.04]
    in: carton-1
  - id: egg-10
    category: egg
    position: [0.02, 0.68, 0.04]
    in: carton-1
  - id: egg-11
    category: egg
    position: [0.06, 0.68, 0.04]
    in: carton-1
  - id: egg-12
    category: egg
    position: [0.10, 0.68, 0.04]
    in: carton-1
  - id: bowl-1
    category: mixing bowl
    position: [-0.35, 0.30, 0.07]
    size: 2
    material: glass
  - id: bowl-2
    category: mixing bowl
    position: [0.30, 0.30, 0.05]
    size: 1
    material: steel
  - id: spoon-1
    category: wooden spoon
    position: [-0.05, 0.15, 0.01]
    material: wood
  - id: spoon-2
    category: wooden spoon
    position: [0.00, 0.15, 0.01]
    material: wood
  - id: spoon-3
    category: wooden spoon
    position: [0.05, 0.15, 0.01]
    material: wood
  - id: pin-1
    category: rolling pin
    position: [0.00, 0.35, 0.03]
  - id: lemon-1
    category: lemon
    position: [0.50, 0.50, 0.03]
  - id: lemon-2
    category: lemon
    position: [0.55, 0.55, 0.03]
  - id: bag-1
    category: bag
    position: [-0.45, 0.60, 0.08]
    contents: flour
    weight: 500 g
