name: g10a-locker-bench
batch: "grounding-r10a"
description: >
  On the locker-room bench: a bottle of Gatorade, a stainless steel water
  bottle full of water, a Clif protein bar, a towel, a small white case
  holding a pair of AirPods, an Old Spice deodorant stick, a combination lock,
  a banana, and a shaker bottle with dry protein powder in it.
requests:
  - text: Throw me the Gatorade.
    kind: brand
    targets: [bottle-1]
  - text: Give me a drink.
    kind: category
    targets: [bottle-1, bottle-2]
    why: the shaker holds only dry powder, not a drink yet
  - text: Something to lock up my locker.
    kind: use
    targets: [lock-1]
  - text: Any snack other than the banana?
    kind: negation
    targets: [bar-1]
  - text: Water or Gatorade, I don't care which.
    kind: alternative
    targets: [bottle-1, bottle-2]
  - text: My music's in that little case. Grab it for me.
    kind: reference
    targets: [case-1]
  - text: A protein snack I don't have to mix.
    kind: combined
    targets: [bar-1]
  - text: I need something with electrolytes.
    kind: property
    targets: [bottle-1]
objects:
  - id: bottle-1
    category: bottle
    brand: gatorade
    contents: sports drink
    position: [-0.50, 0.30, 0.11]
  - id: bottle-2
    category: water bottle
    material: stainless steel
    contents: water
    position: [-0.40, 0.30, 0.12]
  - id: bar-1
    category: protein bar
    brand: clif
    position: [-0.25, 0.20, 0.01]
  - id: towel-1
    category: towel
    position: [-0.05, 0.35, 0.03]
  - id: case-1
    category: earbuds case
    color: white
    size: 1
    position: [0.10, 0.20, 0.02]
  - id: earbuds-1
    category: earbuds
    brand: apple
    model: airpods
    in: case-1
    position: [0.10, 0.20, 0.02]
  - id: deodorant-1
    category: deodorant
    brand: old spice
    position: [0.22, 0.30, 0.06]
  - id: lock-1
    category: lock
    kind: combination
    position: [0.32, 0.18, 0.02]
  - id: banana-1
    category: banana
    position: [0.42, 0.25, 0.02]
  - id: shaker-1
    category: shaker bottle
    contents: protein powder
    position: [0.52, 0.35, 0.10]
