name: r14a-digits-baking-counter
batch: "reading-r14a"
style: "digits"
description: >
  Baking stuff out on the counter: a dozen eggs in an open carton, 3 brown
  (the 3 on the left end) and the other 9 white. A couple of lemons next to
  the carton. 250g of butter softening on a saucer. 1 whisk, 1 measuring jug
  (1 litre).
requests:
  - text: a brown egg
    targets: [egg-1, egg-2, egg-3]
  - text: an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10, egg-11, egg-12]
  - text: a lemon
    targets: [lemon-1, lemon-2]
  - text: the butter
    targets: [butter-1]
  - text: the saucer
    targets: [saucer-1]
  - text: hand me the whisk
    targets: [whisk-1]
objects:
  - id: carton-1
    category: egg carton
    position: [-0.20, 0.35, 0.03]
    state: open
  - id: egg-1
    category: egg
    position: [-0.30, 0.32, 0.04]
    in: carton-1
    color: brown
  - id: egg-2
    category: egg
    position: [-0.30, 0.38, 0.04]
    in: carton-1
    color: brown
  - id: egg-3
    category: egg
    position: [-0.26, 0.32, 0.04]
    in: carton-1
    color: brown
  - id: egg-4
    category: egg
    position: [-0.26, 0.38, 0.04]
    in: carton-1
    color: white
  - id: egg-5
    category: egg
    position: [-0.22, 0.32, 0.04]
    in: carton-1
    color: white
  - id: egg-6
    category: egg
    position: [-0.22, 0.38, 0.04]
    in: carton-1
    color: white
  - id: egg-7
    category: egg
    position: [-0.18, 0.32, 0.04]
    in: carton-1
    color: white
  - id: egg-8
    category: egg
    position: [-0.18, 0.38, 0.04]
    in: carton-1
    color: white
  - id: egg-9
    category: egg
    position: [-0.14, 0.32, 0.04]
    in: carton-1
    color: white
  - id: egg-10
    category: egg
    position: [-0.14, 0.38, 0.04]
    in: carton-1
    color: white
  - id: egg-11
    category: egg
    position: [-0.10, 0.32, 0.04]
    in: carton-1
    color: white
  - id: egg-12
    category: egg
    position: [-0.10, 0.38, 0.04]
    in: carton-1
    color: white
  - id: lemon-1
    category: lemon
    position: [0.02, 0.32, 0.03]
  - id: lemon-2
    category: lemon
    position: [0.05, 0.40, 0.03]
  - id: saucer-1
    category: saucer
    position: [0.25, 0.25, 0.008]
  - id: butter-1
    category: butter
    position: [0.25, 0.25, 0.03]
    rests_on: saucer-1
    weight: 250g
    state: softening
  - id: whisk-1
    category: whisk
    position: [0.20, 0.10, 0.02]
  - id: jug-1
    category: measuring jug
    position: [0.42, 0.45, 0.08]
    capacity: 1 litre
