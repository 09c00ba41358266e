name: r8a-digits-picnic
batch: "reading-r8a"
style: "digits"
description: >
  Picnic stuff on the garden table, ready to pack: 1 egg carton with a dozen hard-boiled eggs,
  3 red plastic cups lined up at the back, 1 thermos of coffee, a couple of lemons, a pair of salad
  tongs and 3 forks on the left.
requests:
  - text: grab me an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10, egg-11, egg-12]
  - text: a red cup
    targets: [cup-1, cup-2, cup-3]
  - text: the salad tongs
    targets: [tongs-1]
  - text: one of the lemons
    targets: [lemon-1, lemon-2]
  - text: the coffee
    targets: [thermos-1]
  - text: a fork
    targets: [fork-1, fork-2, fork-3]
objects:
  - {id: carton-1, category: egg carton, position: [0.10, 0.30, 0.035]}
  - {id: egg-1, category: egg, position: [0.00, 0.28, 0.04], in: carton-1, state: hard-boiled}
  - {id: egg-2, category: egg, position: [0.04, 0.28, 0.04], in: carton-1, state: hard-boiled}
  - {id: egg-3, category: egg, position: [0.08, 0.28, 0.04], in: carton-1, state: hard-boiled}
  - {id: egg-4, category: egg, position: [0.12, 0.28, 0.04], in: carton-1, state: hard-boiled}
  - {id: egg-5, category: egg, position: [0.16, 0.28, 0.04], in: carton-1, state: hard-boiled}
  - {id: egg-6, category: egg, position: [0.20, 0.28, 0.04], in: carton-1, state: hard-boiled}
  - {id: egg-7, category: egg, position: [0.00, 0.32, 0.04], in: carton-1, state: hard-boiled}
  - {id: egg-8, category: egg, position: [0.04, 0.32, 0.04], in: carton-1, state: hard-boiled}
  - {id: egg-9, category: egg, position: [0.08, 0.32, 0.04], in: carton-1, state: hard-boiled}
  - {id: egg-10, category: egg, position: [0.12, 0.32, 0.04], in: carton-1, state: hard-boiled}
  - {id: egg-11, category: egg, position: [0.16, 0.32, 0.04], in: carton-1, state: hard-boiled}
  - {id: egg-12, category: egg, position: [0.20, 0.32, 0.04], in: carton-1, state: hard-boiled}
  - {id: cup-1, category: cup, position: [-0.15, 0.65, 0.05], color: red, material: plastic}
  - {id: cup-2, category: cup, position: [0.00, 0.65, 0.05], color: red, material: plastic}
  - {id: cup-3, category: cup, position: [0.15, 0.65, 0.05], color: red, material: plastic}
  - {id: thermos-1, category: thermos, position: [0.40, 0.45, 0.13], contents: coffee}
  - {id: lemon-1, category: lemon, position: [0.35, 0.20, 0.03]}
  - {id: lemon-2, category: lemon, position: [0.42, 0.20, 0.03]}
  - {id: tongs-1, category: tongs, position: [0.15, 0.12, 0.01], kind: salad}
  - {id: fork-1, category: fork, position: [-0.40, 0.30, 0.005]}
  - {id: fork-2, category: fork, position: [-0.36, 0.30, 0.005]}
  - {id: fork-3, category: fork, position: [-0.32, 0.30, 0.005]}
