name: r6b-digits-kitchen-baking
batch: "reading-r6b"
style: "digits"
description: >
  Baking stuff out on the counter: 1 carton with a dozen eggs on the left, 2
  sticks of butter (1 already unwrapped), a 1 kg bag of flour at the back, 3
  lemons, 1 glass mixing bowl in the middle, a pair of oven mitts, both red, and
  2 wooden spoons on the right.
requests:
  - text: an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10, egg-11, egg-12]
  - text: the unwrapped butter
    targets: [butter-2]
  - text: an oven mitt
    targets: [mitt-1, mitt-2]
  - text: the flour
    targets: [bag-1]
  - text: the baking powder
    targets: []
  - text: a lemon
    targets: [lemon-1, lemon-2, lemon-3]
  - text: a wooden spoon
    targets: [spoon-1, spoon-2]
objects:
  - id: carton-1
    category: egg carton
    position: [-0.40, 0.30, 0.03]
  - id: egg-1
    category: egg
    position: [-0.510, 0.280, 0.04]
    in: carton-1
  - id: egg-2
    category: egg
    position: [-0.465, 0.280, 0.04]
    in: carton-1
  - id: egg-3
    category: egg
    position: [-0.420, 0.280, 0.04]
    in: carton-1
  - id: egg-4
    category: egg
    position: [-0.375, 0.280, 0.04]
    in: carton-1
  - id: egg-5
    category: egg
    position: [-0.330, 0.280, 0.04]
    in: carton-1
  - id: egg-6
    category: egg
    position: [-0.285, 0.280, 0.04]
    in: carton-1
  - id: egg-7
    category: egg
    position: [-0.510, 0.325, 0.04]
    in: carton-1
  - id: egg-8
    category: egg
    position: [-0.465, 0.325, 0.04]
    in: carton-1
  - id: egg-9
    category: egg
    position: [-0.420, 0.325, 0.04]
    in: carton-1
  - id: egg-10
    category: egg
    position: [-0.375, 0.325, 0.04]
    in: carton-1
  - id: egg-11
    category: egg
    position: [-0.330, 0.325, 0.04]
    in: carton-1
  - id: egg-12
    category: egg
    position: [-0.285, 0.325, 0.04]
    in: carton-1
  - id: butter-1
    category: butter
    position: [-0.20, 0.15, 0.02]
  - id: butter-2
    category: butter
    position: [-0.12, 0.15, 0.02]
    state: unwrapped
  - id: bag-1
    category: bag
    position: [0.00, 0.60, 0.10]
    contents: flour
    weight: 1 kg
  - id: lemon-1
    category: lemon
    position: [0.15, 0.45, 0.03]
  - id: lemon-2
    category: lemon
    position: [0.20, 0.47, 0.03]
  - id: lemon-3
    category: lemon
    position: [0.18, 0.41, 0.03]
  - id: bowl-1
    category: mixing bowl
    position: [0.00, 0.30, 0.07]
    material: glass
  - id: mitt-1
    category: oven mitt
    position: [0.15, 0.12, 0.01]
    color: red
  - id: mitt-2
    category: oven mitt
    position: [0.22, 0.12, 0.01]
    color: red
  - id: spoon-1
    category: wooden spoon
    position: [0.45, 0.25, 0.01]
    material: wood
  - id: spoon-2
    category: wooden spoon
    position: [0.48, 0.30, 0.01]
    material: wood
