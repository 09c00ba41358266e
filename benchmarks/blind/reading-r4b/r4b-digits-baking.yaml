name: r4b-digits-baking
batch: "reading-r4b"
style: "digits"
description: >
  Baking stuff out on the kitchen counter. Half a dozen eggs in the carton, 2 bags
  of flour (1 plain, 1 self-raising), a 250 g block of butter, 3 mixing bowls nested
  one inside the other, a couple of wooden spoons, 4 lemons and 1 whisk.
requests:
  - text: an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6]
  - text: the self-raising flour
    targets: [bag-2]
  - text: the smallest bowl
    targets: [bowl-3]
  - text: the biggest mixing bowl
    targets: [bowl-1]
  - text: a wooden spoon
    targets: [spoon-1, spoon-2]
  - text: the butter
    targets: [butter-1]
  - text: the whisk
    targets: [whisk-1]
objects:
  - {id: carton-1, category: egg carton, position: [-0.40, 0.40, 0.035]}
  - {id: egg-1, category: egg, in: carton-1, position: [-0.44, 0.38, 0.04]}
  - {id: egg-2, category: egg, in: carton-1, position: [-0.40, 0.38, 0.04]}
  - {id: egg-3, category: egg, in: carton-1, position: [-0.36, 0.38, 0.04]}
  - {id: egg-4, category: egg, in: carton-1, position: [-0.44, 0.42, 0.04]}
  - {id: egg-5, category: egg, in: carton-1, position: [-0.40, 0.42, 0.04]}
  - {id: egg-6, category: egg, in: carton-1, position: [-0.36, 0.42, 0.04]}
  - {id: bag-1, category: bag, contents: flour, kind: plain, position: [-0.15, 0.65, 0.12]}
  - {id: bag-2, category: bag, contents: flour, kind: self-raising, position: [0.00, 0.65, 0.12]}
  - {id: butter-1, category: butter, weight: "250 g", position: [0.20, 0.25, 0.02]}
  - {id: bowl-1, category: bowl, kind: mixing, size: 3, position: [0.30, 0.55, 0.07]}
  - {id: bowl-2, category: bowl, kind: mixing, size: 2, in: bowl-1, position: [0.30, 0.55, 0.08]}
  - {id: bowl-3, category: bowl, kind: mixing, size: 1, in: bowl-2, position: [0.30, 0.55, 0.09]}
  - {id: spoon-1, category: spoon, material: wooden, position: [0.05, 0.15, 0.01]}
  - {id: spoon-2, category: spoon, material: wooden, position: [0.10, 0.17, 0.01]}
  - {id: lemon-1, category: lemon, position: [0.45, 0.20, 0.035]}
  - {id: lemon-2, category: lemon, position: [0.52, 0.22, 0.035]}
  - {id: lemon-3, category: lemon, position: [0.48, 0.28, 0.035]}
  - {id: lemon-4, category: lemon, position: [0.55, 0.30, 0.035]}
  - {id: whisk-1, category: whisk, position: [-0.10, 0.25, 0.02]}
