name: r9b-digits-kitchen
batch: "reading-r9b"
style: "digits"
description: >
  Baking day. On the counter: a box of 12 eggs (well, 10 now, 2 are already in the mixing bowl),
  3 wooden spoons, a pair of oven gloves, 1 bag of flour and 2 sticks of butter.
requests:
  - text: an oven glove
    targets: [glove-1, glove-2]
  - text: a wooden spoon
    targets: [spoon-1, spoon-2, spoon-3]
  - text: the flour
    targets: [bag-1]
  - text: one of the eggs in the mixing bowl
    targets: [egg-11, egg-12]
  - text: a stick of butter
    targets: [butter-1, butter-2]
objects:
  - {id: box-1, category: egg box, position: [-0.3, 0.3, 0.04]}
  - {id: egg-1, category: egg, in: box-1, position: [-0.38, 0.28, 0.05]}
  - {id: egg-2, category: egg, in: box-1, position: [-0.34, 0.28, 0.05]}
  - {id: egg-3, category: egg, in: box-1, position: [-0.3, 0.28, 0.05]}
  - {id: egg-4, category: egg, in: box-1, position: [-0.26, 0.28, 0.05]}
  - {id: egg-5, category: egg, in: box-1, position: [-0.22, 0.28, 0.05]}
  - {id: egg-6, category: egg, in: box-1, position: [-0.38, 0.32, 0.05]}
  - {id: egg-7, category: egg, in: box-1, position: [-0.34, 0.32, 0.05]}
  - {id: egg-8, category: egg, in: box-1, position: [-0.3, 0.32, 0.05]}
  - {id: egg-9, category: egg, in: box-1, position: [-0.26, 0.32, 0.05]}
  - {id: egg-10, category: egg, in: box-1, position: [-0.22, 0.32, 0.05]}
  - {id: bowl-1, category: mixing bowl, position: [0.0, 0.3, 0.06]}
  - {id: egg-11, category: egg, in: bowl-1, position: [-0.02, 0.3, 0.03]}
  - {id: egg-12, category: egg, in: bowl-1, position: [0.02, 0.3, 0.03]}
  - {id: spoon-1, category: spoon, material: wooden, position: [0.2, 0.1, 0.01]}
  - {id: spoon-2, category: spoon, material: wooden, position: [0.24, 0.1, 0.01]}
  - {id: spoon-3, category: spoon, material: wooden, position: [0.28, 0.1, 0.01]}
  - {id: glove-1, category: oven glove, position: [0.4, 0.35, 0.01]}
  - {id: glove-2, category: oven glove, position: [0.45, 0.35, 0.01]}
  - {id: bag-1, category: bag, contents: flour, position: [0.2, 0.5, 0.1]}
  - {id: butter-1, category: butter, position: [-0.1, 0.1, 0.02]}
  - {id: butter-2, category: butter, position: [-0.05, 0.1, 0.02]}
