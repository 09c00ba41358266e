name: r12a-digits-baking
batch: "reading-r12a"
style: "digits"
description: >
  Baking stuff out on the kitchen table: 12 eggs in the egg box, 2 sticks of
  butter, 1 bag of flour (already opened), a pair of wooden spoons, 3 mixing
  bowls nested inside each other, and a couple of lemons.
requests:
  - text: grab me an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10, egg-11, egg-12]
  - text: the biggest bowl
    targets: [bowl-1]
  - text: the smallest mixing bowl
    targets: [bowl-3]
  - text: a wooden spoon
    targets: [spoon-1, spoon-2]
  - text: the flour
    targets: [bag-1]
  - text: a lemon
    targets: [lemon-1, lemon-2]
  - text: one stick of butter
    targets: [butter-1, butter-2]
objects:
  - id: box-1
    category: egg box
    position: [-0.35, 0.3, 0.035]
  - id: egg-1
    category: egg
    position: [-0.45, 0.28, 0.045]
    in: box-1
  - id: egg-2
    category: egg
    position: [-0.41, 0.28, 0.045]
    in: box-1
  - id: egg-3
    category: egg
    position: [-0.37, 0.28, 0.045]
    in: box-1
  - id: egg-4
    category: egg
    position: [-0.33, 0.28, 0.045]
    in: box-1
  - id: egg-5
    category: egg
    position: [-0.29, 0.28, 0.045]
    in: box-1
  - id: egg-6
    category: egg
    position: [-0.25, 0.28, 0.045]
    in: box-1
  - id: egg-7
    category: egg
    position: [-0.45, 0.32, 0.045]
    in: box-1
  - id: egg-8
    category: egg
    position: [-0.41, 0.32, 0.045]
    in: box-1
  - id: egg-9
    category: egg
    position: [-0.37, 0.32, 0.045]
    in: box-1
  - id: egg-10
    category: egg
    position: [-0.33, 0.32, 0.045]
    in: box-1
  - id: egg-11
    category: egg
    position: [-0.29, 0.32, 0.045]
    in: box-1
  - id: egg-12
    category: egg
    position: [-0.25, 0.32, 0.045]
    in: box-1
  - id: butter-1
    category: butter
    position: [-0.1, 0.15, 0.02]
  - id: butter-2
    category: butter
    position: [-0.05, 0.15, 0.02]
  - id: bag-1
    category: bag
    position: [0.1, 0.55, 0.1]
    contents: flour
    state: opened
  - id: spoon-1
    category: spoon
    position: [0.15, 0.15, 0.01]
    material: wooden
  - id: spoon-2
    category: spoon
    position: [0.2, 0.15, 0.01]
    material: wooden
  - id: bowl-1
    category: mixing bowl
    position: [0.38, 0.4, 0.06]
    size: 3
  - id: bowl-2
    category: mixing bowl
    position: [0.38, 0.4, 0.07]
    in: bowl-1
    size: 2
  - id: bowl-3
    category: mixing bowl
    position: [0.38, 0.4, 0.08]
    in: bowl-2
    size: 1
  - id: lemon-1
    category: lemon
    position: [0.5, 0.15, 0.035]
  - id: lemon-2
    category: lemon
    position: [0.55, 0.18, 0.035]
