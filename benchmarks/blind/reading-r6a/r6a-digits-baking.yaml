name: r6a-digits-baking
batch: "reading-r6a"
style: "digits"
description: >
  Baking day, kitchen counter. Half a dozen eggs in the egg box, lid open. 2 sticks of butter
  softening on the right. 1 bag of flour at the back. 3 mixing bowls stacked inside each other,
  biggest at the bottom. Also a pair of oven mitts, a couple of wooden spoons and 1 whisk.
requests:
  - text: "an egg"
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6]
  - text: "the biggest bowl"
    targets: [bowl-1]
  - text: "the smallest mixing bowl"
    targets: [bowl-3]
  - text: "an oven mitt"
    targets: [mitt-1, mitt-2]
  - text: "the flour"
    targets: [bag-1]
  - text: "the whisk"
    targets: [whisk-1]
  - text: "some butter"
    targets: [butter-1, butter-2]
objects:
  - id: carton-1
    category: egg box
    position: [-0.35, 0.3, 0.035]
    state: open
  - id: egg-1
    category: egg
    position: [-0.4, 0.28, 0.04]
    in: carton-1
  - id: egg-2
    category: egg
    position: [-0.35, 0.28, 0.04]
    in: carton-1
  - id: egg-3
    category: egg
    position: [-0.3, 0.28, 0.04]
    in: carton-1
  - id: egg-4
    category: egg
    position: [-0.4, 0.32, 0.04]
    in: carton-1
  - id: egg-5
    category: egg
    position: [-0.35, 0.32, 0.04]
    in: carton-1
  - id: egg-6
    category: egg
    position: [-0.3, 0.32, 0.04]
    in: carton-1
  - id: butter-1
    category: butter
    position: [0.4, 0.3, 0.015]
    kind: stick
    state: softening
  - id: butter-2
    category: butter
    position: [0.45, 0.3, 0.015]
    kind: stick
    state: softening
  - id: bag-1
    category: bag
    position: [0.0, 0.7, 0.1]
    contents: flour
  - id: bowl-1
    category: mixing bowl
    position: [0.0, 0.35, 0.06]
    size: 3
  - id: bowl-2
    category: mixing bowl
    position: [0.0, 0.35, 0.07]
    rests_on: bowl-1
    size: 2
  - id: bowl-3
    category: mixing bowl
    position: [0.0, 0.35, 0.08]
    rests_on: bowl-2
    size: 1
  - id: mitt-1
    category: oven mitt
    position: [-0.4, 0.6, 0.01]
  - id: mitt-2
    category: oven mitt
    position: [-0.3, 0.6, 0.01]
  - id: spoon-1
    category: spoon
    position: [0.25, 0.6, 0.01]
    material: wooden
  - id: spoon-2
    category: spoon
    position: [0.3, 0.6, 0.01]
    material: wooden
  - id: whisk-1
    category: whisk
    position: [0.2, 0.15, 0.02]
