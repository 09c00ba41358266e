name: r5b-digits-baking
batch: "reading-r5b"
style: "digits"
description: >
  Baking day. On the kitchen table: a dozen eggs in their box, a 1 kg bag of
  flour, 3 sticks of butter, 1 mixing bowl, a couple of wooden spoons, 2 oven
  gloves and a jug with 250 ml of milk in it.
requests:
  - text: an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10, egg-11, egg-12]
  - text: a stick of butter
    targets: [butter-1, butter-2, butter-3]
  - text: the flour
    targets: [bag-1]
  - text: a wooden spoon
    targets: [spoon-1, spoon-2]
  - text: the milk
    targets: [jug-1]
  - text: the egg box
    targets: [box-1]
  - text: an oven glove
    targets: [glove-1, glove-2]
objects:
  - {id: box-1, category: egg box, position: [-0.35, 0.40, 0.04]}
  - {id: egg-1, category: egg, position: [-0.45, 0.37, 0.05], in: box-1}
  - {id: egg-2, category: egg, position: [-0.41, 0.37, 0.05], in: box-1}
  - {id: egg-3, category: egg, position: [-0.37, 0.37, 0.05], in: box-1}
  - {id: egg-4, category: egg, position: [-0.33, 0.37, 0.05], in: box-1}
  - {id: egg-5, category: egg, position: [-0.29, 0.37, 0.05], in: box-1}
  - {id: egg-6, category: egg, position: [-0.25, 0.37, 0.05], in: box-1}
  - {id: egg-7, category: egg, position: [-0.45, 0.43, 0.05], in: box-1}
  - {id: egg-8, category: egg, position: [-0.41, 0.43, 0.05], in: box-1}
  - {id: egg-9, category: egg, position: [-0.37, 0.43, 0.05], in: box-1}
  - {id: egg-10, category: egg, position: [-0.33, 0.43, 0.05], in: box-1}
  - {id: egg-11, category: egg, position: [-0.29, 0.43, 0.05], in: box-1}
  - {id: egg-12, category: egg, position: [-0.25, 0.43, 0.05], in: box-1}
  - {id: bag-1, category: bag, position: [-0.05, 0.50, 0.08], contents: flour, weight: 1 kg}
  - {id: butter-1, category: butter, position: [0.15, 0.20, 0.02]}
  - {id: butter-2, category: butter, position: [0.20, 0.20, 0.02]}
  - {id: butter-3, category: butter, position: [0.25, 0.20, 0.02]}
  - {id: bowl-1, category: mixing bowl, position: [0.00, 0.20, 0.07]}
  - {id: spoon-1, category: wooden spoon, position: [-0.20, 0.12, 0.01]}
  - {id: spoon-2, category: wooden spoon, position: [-0.15, 0.12, 0.01]}
  - {id: glove-1, category: oven glove, position: [0.40, 0.45, 0.02]}
  - {id: glove-2, category: oven glove, position: [0.45, 0.35, 0.02]}
  - {id: jug-1, category: jug, position: [0.30, 0.55, 0.08], contents: milk, volume: 250 ml}
