name: r14b-digits-bakery
batch: "reading-r14b"
style: "digits"
description: >-
  Prep counter at the bakery, 6 am: 1 carton with 6 eggs, 2 bags of flour (1
  white, 1 whole wheat), a pair of wooden rolling pins, 3 mixing bowls nested
  with the smallest on the inside, and a couple of lemons next to the sugar jar.
requests:
  - text: an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6]
  - text: the whole wheat flour
    targets: [bag-2]
  - text: the smallest bowl
    targets: [bowl-3]
  - text: a rolling pin
    targets: [rolling-pin-1, rolling-pin-2]
  - text: one lemon
    targets: [lemon-1, lemon-2]
  - text: pass me the sugar
    targets: [jar-1]
  - text: the biggest mixing bowl
    targets: [bowl-1]
objects:
  - id: carton-1
    category: carton
    position: [-0.40, 0.50, 0.03]
  - id: egg-1
    category: egg
    position: [-0.45, 0.48, 0.04]
    in: carton-1
  - id: egg-2
    category: egg
    position: [-0.40, 0.48, 0.04]
    in: carton-1
  - id: egg-3
    category: egg
    position: [-0.35, 0.48, 0.04]
    in: carton-1
  - id: egg-4
    category: egg
    position: [-0.45, 0.53, 0.04]
    in: carton-1
  - id: egg-5
    category: egg
    position: [-0.40, 0.53, 0.04]
    in: carton-1
  - id: egg-6
    category: egg
    position: [-0.35, 0.53, 0.04]
    in: carton-1
  - id: bag-1
    category: bag
    position: [-0.10, 0.65, 0.12]
    contents: white flour
  - id: bag-2
    category: bag
    position: [0.05, 0.65, 0.12]
    contents: whole wheat flour
  - id: rolling-pin-1
    category: rolling pin
    position: [0.00, 0.15, 0.03]
    material: wooden
  - id: rolling-pin-2
    category: rolling pin
    position: [0.00, 0.22, 0.03]
    material: wooden
  - id: bowl-1
    category: bowl
    position: [0.35, 0.40, 0.07]
    kind: mixing
    size: 3
  - id: bowl-2
    category: bowl
    position: [0.35, 0.40, 0.08]
    in: bowl-1
    kind: mixing
    size: 2
  - id: bowl-3
    category: bowl
    position: [0.35, 0.40, 0.09]
    in: bowl-2
    kind: mixing
    size: 1
  - id: jar-1
    category: jar
    position: [0.45, 0.70, 0.08]
    contents: sugar
  - id: lemon-1
    category: lemon
    position: [0.32, 0.70, 0.03]
  - id: lemon-2
    category: lemon
    position: [0.36, 0.74, 0.03]
