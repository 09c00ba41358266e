name: r5a-digits-breakfast
batch: "reading-r5a"
style: "digits"
description: >
  Breakfast table for 3: a dozen eggs still in the carton, 1 frying pan, 3
  forks, 2 knives, a pair of oven gloves next to the pan, a couple of lemons
  and 1 jug of milk.
requests:
  - text: get me an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10, egg-11, egg-12]
  - text: a fork
    targets: [fork-1, fork-2, fork-3]
  - text: pass me a knife
    targets: [knife-1, knife-2]
  - text: an oven glove
    targets: [glove-1, glove-2]
  - text: the milk
    targets: [jug-1]
  - text: a lemon
    targets: [lemon-1, lemon-2]
  - text: the frying pan
    targets: [pan-1]
objects:
  - {id: carton-1, category: egg carton, position: [-0.35, 0.45, 0.03]}
  - {id: egg-1, category: egg, position: [-0.47, 0.43, 0.04], in: carton-1}
  - {id: egg-2, category: egg, position: [-0.43, 0.43, 0.04], in: carton-1}
  - {id: egg-3, category: egg, position: [-0.38, 0.43, 0.04], in: carton-1}
  - {id: egg-4, category: egg, position: [-0.32, 0.43, 0.04], in: carton-1}
  - {id: egg-5, category: egg, position: [-0.28, 0.43, 0.04], in: carton-1}
  - {id: egg-6, category: egg, position: [-0.22, 0.43, 0.04], in: carton-1}
  - {id: egg-7, category: egg, position: [-0.47, 0.47, 0.04], in: carton-1}
  - {id: egg-8, category: egg, position: [-0.43, 0.47, 0.04], in: carton-1}
  - {id: egg-9, category: egg, position: [-0.38, 0.47, 0.04], in: carton-1}
  - {id: egg-10, category: egg, position: [-0.32, 0.47, 0.04], in: carton-1}
  - {id: egg-11, category: egg, position: [-0.28, 0.47, 0.04], in: carton-1}
  - {id: egg-12, category: egg, position: [-0.22, 0.47, 0.04], in: carton-1}
  - {id: pan-1, category: frying pan, position: [0.30, 0.45, 0.03]}
  - {id: fork-1, category: fork, position: [-0.30, 0.10, 0.005]}
  - {id: fork-2, category: fork, position: [0.00, 0.10, 0.005]}
  - {id: fork-3, category: fork, position: [0.30, 0.10, 0.005]}
  - {id: knife-1, category: knife, position: [-0.22, 0.10, 0.005]}
  - {id: knife-2, category: knife, position: [0.08, 0.10, 0.005]}
  - {id: glove-1, category: oven glove, position: [0.50, 0.40, 0.01]}
  - {id: glove-2, category: oven glove, position: [0.50, 0.52, 0.01]}
  - {id: lemon-1, category: lemon, position: [-0.05, 0.40, 0.03]}
  - {id: lemon-2, category: lemon, position: [0.03, 0.42, 0.03]}
  - {id: jug-1, category: jug, position: [0.00, 0.60, 0.10], contents: milk}
