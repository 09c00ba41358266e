name: g10b-gym-locker-bench
batch: "grounding-r10b"
description: >
  A bench in a gym locker room with a Hydro Flask of water, a bottle of blue
  Gatorade, a can of Monster energy drink, a Clif bar, a white towel, an Old
  Spice deodorant, a pair of AirPods in their case, a padlock, a green
  resistance band, a shaker bottle of protein shake, a banana and a roll of
  athletic tape.
requests:
  - text: "I'm dripping with sweat."
    kind: need
    targets: [towel-1]
  - text: "Have you seen my AirPods?"
    kind: brand
    targets: [earbuds-1]
  - text: "Something high in protein."
    kind: property
    targets: [shaker-1, bar-1]
    why: the protein shake clearly; a Clif bar also has a fair amount of protein.
  - text: "A drink without caffeine that isn't plain water."
    kind: combined
    targets: [bottle-2, shaker-1]
    why: Monster has caffeine and the Hydro Flask is water.
  - text: "Grab me something to eat."
    kind: category
    targets: [bar-1, banana-1]
    why: the protein shake is a drink.
  - text: "Something to lock my locker with."
    kind: use
    targets: [lock-1]
  - text: "The Gatorade or the Monster, either one."
    kind: alternative
    targets: [bottle-2, can-1]
  - text: "Any drink that's not the energy drink?"
    kind: negation
    targets: [bottle-1, bottle-2, shaker-1]
objects:
  - id: bottle-1
    category: bottle
    brand: hydro flask
    contents: water
    position: [-0.60, 0.15, 0.13]
  - id: bottle-2
    category: bottle
    brand: gatorade
    contents: sports drink
    color: blue
    position: [-0.50, 0.18, 0.11]
  - id: can-1
    category: can
    brand: monster
    contents: energy drink
    position: [-0.40, 0.15, 0.08]
  - id: bar-1
    category: protein bar
    brand: clif
    position: [-0.20, 0.10, 0.01]
  - id: towel-1
    category: towel
    color: white
    position: [0.00, 0.15, 0.03]
  - id: deodorant-1
    category: deodorant
    brand: old spice
    position: [0.15, 0.20, 0.06]
  - id: case-1
    category: earbud case
    position: [0.25, 0.10, 0.015]
  - id: earbuds-1
    category: earbuds
    brand: airpods
    position: [0.25, 0.10, 0.015]
    in: case-1
  - id: lock-1
    category: padlock
    position: [0.35, 0.12, 0.02]
  - id: band-1
    category: resistance band
    color: green
    position: [0.50, 0.15, 0.01]
  - id: shaker-1
    category: shaker bottle
    contents: protein shake
    position: [-0.30, 0.20, 0.10]
  - id: banana-1
    category: banana
    position: [-0.10, 0.20, 0.02]
  - id: tape-1
    category: tape
    kind: athletic
    position: [0.60, 0.12, 0.02]
