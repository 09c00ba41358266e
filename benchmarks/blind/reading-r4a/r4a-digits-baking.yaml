name: r4a-digits-baking
batch: "reading-r4a"
style: "digits"
description: >
  Baking stuff out on the counter: a carton of 12 eggs (I used 2 already, so
  10 left in it), 3 mixing bowls nested inside each other, 1 bag of flour, a
  couple of wooden spoons and a pair of oven mitts. Also 2 sticks of butter and
  a 1 litre bottle of milk at the back.
requests:
  - text: "an egg"
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10]
  - text: "the smallest bowl"
    targets: [bowl-3]
  - text: "the biggest mixing bowl"
    targets: [bowl-1]
  - text: "a wooden spoon"
    targets: [spoon-1, spoon-2]
  - text: "the flour"
    targets: [bag-1]
  - text: "an oven mitt"
    targets: [mitt-1, mitt-2]
  - text: "the milk"
    targets: [bottle-1]
objects:
  - id: carton-1
    category: carton
    position: [-0.35, 0.4, 0.04]
    contents: eggs
  - id: egg-1
    category: egg
    position: [-0.43, 0.37, 0.05]
    in: carton-1
  - id: egg-2
    category: egg
    position: [-0.39, 0.37, 0.05]
    in: carton-1
  - id: egg-3
    category: egg
    position: [-0.35, 0.37, 0.05]
    in: carton-1
  - id: egg-4
    category: egg
    position: [-0.31, 0.37, 0.05]
    in: carton-1
  - id: egg-5
    category: egg
    position: [-0.27, 0.37, 0.05]
    in: carton-1
  - id: egg-6
    category: egg
    position: [-0.43, 0.43, 0.05]
    in: carton-1
  - id: egg-7
    category: egg
    position: [-0.39, 0.43, 0.05]
    in: carton-1
  - id: egg-8
    category: egg
    position: [-0.35, 0.43, 0.05]
    in: carton-1
  - id: egg-9
    category: egg
    position: [-0.31, 0.43, 0.05]
    in: carton-1
  - id: egg-10
    category: egg
    position: [-0.27, 0.43, 0.05]
    in: carton-1
  - id: bowl-1
    category: mixing bowl
    position: [0.1, 0.45, 0.06]
    size: 3
  - id: bowl-2
    category: mixing bowl
    position: [0.1, 0.45, 0.07]
    in: bowl-1
    size: 2
  - id: bowl-3
    category: mixing bowl
    position: [0.1, 0.45, 0.08]
    in: bowl-2
    size: 1
  - id: bag-1
    category: bag
    position: [0.4, 0.5, 0.12]
    contents: flour
  - id: spoon-1
    category: wooden spoon
    position: [0.3, 0.2, 0.01]
  - id: spoon-2
    category: wooden spoon
    position: [0.36, 0.22, 0.01]
  - id: mitt-1
    category: oven mitt
    position: [-0.1, 0.2, 0.02]
  - id: mitt-2
    category: oven mitt
    position: [-0.16, 0.25, 0.02]
  - id: butter-1
    category: butter
    position: [0.1, 0.22, 0.02]
  - id: butter-2
    category: butter
    position: [0.16, 0.22, 0.02]
  - id: bottle-1
    category: bottle
    position: [0.0, 0.7, 0.13]
    contents: milk
    volume: "1 litre"
