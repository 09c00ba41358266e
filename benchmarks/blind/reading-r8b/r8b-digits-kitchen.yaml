name: r8b-digits-kitchen
batch: "reading-r8b"
style: "digits"
description: >
  Baking stuff out on the kitchen table. 1 egg carton, it was 12 eggs but 2
  went into the batter so 10 left in it. Big mixing bowl with the batter in
  it. 2 sticks of butter, 1 still wrapped and 1 unwrapped. 3 wooden spoons,
  a couple of measuring cups, 1 bag of flour (1 kg) and 1 bag of sugar.
requests:
  - text: an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10]
  - text: the unwrapped butter
    targets: [butter-2]
  - text: some butter
    targets: [butter-1, butter-2]
  - text: the flour
    targets: [bag-1]
  - text: a wooden spoon
    targets: [spoon-1, spoon-2, spoon-3]
  - text: a measuring cup
    targets: [measuring-cup-1, measuring-cup-2]
  - text: the bowl with the batter
    targets: [bowl-1]
objects:
  - id: carton-1
    category: egg carton
    position: [-0.35, 0.45, 0.035]
  - id: egg-1
    category: egg
    in: carton-1
    position: [-0.43, 0.43, 0.04]
  - id: egg-2
    category: egg
    in: carton-1
    position: [-0.39, 0.43, 0.04]
  - id: egg-3
    category: egg
    in: carton-1
    position: [-0.35, 0.43, 0.04]
  - id: egg-4
    category: egg
    in: carton-1
    position: [-0.31, 0.43, 0.04]
  - id: egg-5
    category: egg
    in: carton-1
    position: [-0.27, 0.43, 0.04]
  - id: egg-6
    category: egg
    in: carton-1
    position: [-0.43, 0.47, 0.04]
  - id: egg-7
    category: egg
    in: carton-1
    position: [-0.39, 0.47, 0.04]
  - id: egg-8
    category: egg
    in: carton-1
    position: [-0.35, 0.47, 0.04]
  - id: egg-9
    category: egg
    in: carton-1
    position: [-0.31, 0.47, 0.04]
  - id: egg-10
    category: egg
    in: carton-1
    position: [-0.27, 0.47, 0.04]
  - id: bowl-1
    category: mixing bowl
    contents: batter
    size: big
    position: [0.0, 0.4, 0.07]
  - id: butter-1
    category: butter
    state: wrapped
    position: [0.3, 0.2, 0.02]
  - id: butter-2
    category: butter
    state: unwrapped
    position: [0.38, 0.2, 0.02]
  - id: spoon-1
    category: wooden spoon
    position: [-0.1, 0.12, 0.01]
  - id: spoon-2
    category: wooden spoon
    position: [-0.05, 0.12, 0.01]
  - id: spoon-3
    category: wooden spoon
    position: [0.0, 0.12, 0.01]
  - id: measuring-cup-1
    category: measuring cup
    position: [0.2, 0.55, 0.03]
  - id: measuring-cup-2
    category: measuring cup
    position: [0.27, 0.55, 0.03]
  - id: bag-1
    category: bag
    contents: flour
    weight: "1 kg"
    position: [0.45, 0.6, 0.1]
  - id: bag-2
    category: bag
    contents: sugar
    position: [0.5, 0.45, 0.08]
