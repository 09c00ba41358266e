name: r11a-digits-kitchen
batch: "reading-r11a"
style: "digits"
description: >
  On the counter: 1 egg carton with 12 eggs (2 rows of 6), the 4 at the left end are
  brown and the other 8 are white. 3 forks next to it. A pair of tongs, 2 mixing bowls
  at the back (the bigger one's glass), and a couple of lemons on the right.
requests:
  - text: "a brown egg"
    targets: [egg-1, egg-2, egg-7, egg-8]
  - text: "an egg"
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10, egg-11, egg-12]
  - text: "the bigger bowl"
    targets: [bowl-1]
  - text: "a fork"
    targets: [fork-1, fork-2, fork-3]
  - text: "the tongs"
    targets: [tongs-1]
  - text: "one of the lemons"
    targets: [lemon-1, lemon-2]
objects:
  - id: carton-1
    category: egg carton
    position: [-0.25, 0.3, 0.03]
  - id: egg-1
    category: egg
    position: [-0.35, 0.28, 0.045]
    in: carton-1
    color: brown
  - id: egg-2
    category: egg
    position: [-0.31, 0.28, 0.045]
    in: carton-1
    color: brown
  - id: egg-3
    category: egg
    position: [-0.27, 0.28, 0.045]
    in: carton-1
    color: white
  - id: egg-4
    category: egg
    position: [-0.23, 0.28, 0.045]
    in: carton-1
    color: white
  - id: egg-5
    category: egg
    position: [-0.19, 0.28, 0.045]
    in: carton-1
    color: white
  - id: egg-6
    category: egg
    position: [-0.15, 0.28, 0.045]
    in: carton-1
    color: white
  - id: egg-7
    category: egg
    position: [-0.35, 0.32, 0.045]
    in: carton-1
    color: brown
  - id: egg-8
    category: egg
    position: [-0.31, 0.32, 0.045]
    in: carton-1
    color: brown
  - id: egg-9
    category: egg
    position: [-0.27, 0.32, 0.045]
    in: carton-1
    color: white
  - id: egg-10
    category: egg
    position: [-0.23, 0.32, 0.045]
    in: carton-1
    color: white
  - id: egg-11
    category: egg
    position: [-0.19, 0.32, 0.045]
    in: carton-1
    color: white
  - id: egg-12
    category: egg
    position: [-0.15, 0.32, 0.045]
    in: carton-1
    color: white
  - id: fork-1
    category: fork
    position: [0.0, 0.2, 0.005]
  - id: fork-2
    category: fork
    position: [0.04, 0.2, 0.005]
  - id: fork-3
    category: fork
    position: [0.08, 0.2, 0.005]
  - id: tongs-1
    category: tongs
    position: [0.15, 0.35, 0.01]
  - id: bowl-1
    category: mixing bowl
    position: [-0.1, 0.65, 0.06]
    size: 2
    material: glass
  - id: bowl-2
    category: mixing bowl
    position: [0.15, 0.65, 0.05]
    size: 1
  - id: lemon-1
    category: lemon
    position: [0.45, 0.3, 0.03]
  - id: lemon-2
    category: lemon
    position: [0.5, 0.34, 0.03]
