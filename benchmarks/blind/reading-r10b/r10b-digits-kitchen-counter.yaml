name: r10b-digits-kitchen-counter
batch: "reading-r10b"
style: "digits"
description: >
  Counter: carton of 12 eggs in the middle, lid open, 2 brown ones in the
  front left corner and the other 10 white. 3 forks and 2 butter knives on
  the left. A couple of red onions and 1 lemon at the back. A pair of
  chopsticks on the right, crossed.
requests:
  - text: hand me an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10, egg-11, egg-12]
  - text: one of the brown eggs
    targets: [egg-1, egg-2]
  - text: the egg carton
    targets: [carton-1]
  - text: a fork
    targets: [fork-1, fork-2, fork-3]
  - text: pass a red onion
    targets: [onion-1, onion-2]
  - text: the lemon
    targets: [lemon-1]
  - text: a chopstick
    targets: [chopstick-1, chopstick-2]
objects:
  - id: carton-1
    category: egg carton
    position: [0.0, 0.4, 0.03]
    state: open
  - id: egg-1
    category: egg
    position: [-0.125, 0.37, 0.04]
    in: carton-1
    color: brown
  - id: egg-2
    category: egg
    position: [-0.075, 0.37, 0.04]
    in: carton-1
    color: brown
  - id: egg-3
    category: egg
    position: [-0.025, 0.37, 0.04]
    in: carton-1
    color: white
  - id: egg-4
    category: egg
    position: [0.025, 0.37, 0.04]
    in: carton-1
    color: white
  - id: egg-5
    category: egg
    position: [0.075, 0.37, 0.04]
    in: carton-1
    color: white
  - id: egg-6
    category: egg
    position: [0.125, 0.37, 0.04]
    in: carton-1
    color: white
  - id: egg-7
    category: egg
    position: [-0.125, 0.43, 0.04]
    in: carton-1
    color: white
  - id: egg-8
    category: egg
    position: [-0.075, 0.43, 0.04]
    in: carton-1
    color: white
  - id: egg-9
    category: egg
    position: [-0.025, 0.43, 0.04]
    in: carton-1
    color: white
  - id: egg-10
    category: egg
    position: [0.025, 0.43, 0.04]
    in: carton-1
    color: white
  - id: egg-11
    category: egg
    position: [0.075, 0.43, 0.04]
    in: carton-1
    color: white
  - id: egg-12
    category: egg
    position: [0.125, 0.43, 0.04]
    in: carton-1
    color: white
  - id: fork-1
    category: fork
    position: [-0.45, 0.2, 0.005]
  - id: fork-2
    category: fork
    position: [-0.42, 0.2, 0.005]
  - id: fork-3
    category: fork
    position: [-0.39, 0.2, 0.005]
  - id: knife-1
    category: butter knife
    position: [-0.33, 0.2, 0.005]
  - id: knife-2
    category: butter knife
    position: [-0.3, 0.2, 0.005]
  - id: onion-1
    category: onion
    position: [-0.1, 0.75, 0.035]
    color: red
  - id: onion-2
    category: onion
    position: [0.0, 0.75, 0.035]
    color: red
  - id: lemon-1
    category: lemon
    position: [0.15, 0.75, 0.03]
  - id: chopstick-1
    category: chopstick
    position: [0.4, 0.3, 0.005]
  - id: chopstick-2
    category: chopstick
    position: [0.4, 0.3, 0.012]
    rests_on: chopstick-1
