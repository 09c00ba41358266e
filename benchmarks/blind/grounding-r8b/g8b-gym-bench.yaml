name: g8b-gym-bench
batch: "grounding-r8b"
description: >
  A bench by the gym lockers with a steel Hydro Flask of water, a bottle of
  blue Gatorade, a can of Red Bull, a Clif protein bar, a white towel, an Old
  Spice deodorant, a pair of Apple earbuds, a tub of chocolate protein powder,
  an empty shaker bottle, a padlock, a green resistance band and a banana.
requests:
  - text: "I need something with a kick before I lift."
    kind: property
    targets: [can-1]
    why: Red Bull is the only drink with caffeine.
  - text: "I'm dripping with sweat here."
    kind: need
    targets: [towel-1]
  - text: "A snack with some protein in it."
    kind: combined
    targets: [bar-1]
    why: The protein powder is not a snack on its own.
  - text: "See that green thing? Pass it over."
    kind: reference
    targets: [band-1]
  - text: "Something to drink, just not the Red Bull."
    kind: negation
    targets: [bottle-1, bottle-2]
  - text: "I could use some fruit before the run."
    kind: category
    targets: [banana-1]
  - text: "Gatorade me, please."
    kind: brand
    targets: [bottle-2]
  - text: "Toss me the Monster."
    kind: brand
    targets: []
    why: The energy drink is a Red Bull, not a Monster.
objects:
  - id: bottle-1
    category: water bottle
    brand: hydro flask
    material: steel
    contents: water
    position: [-0.50, 0.20, 0.12]
  - id: bottle-2
    category: bottle
    brand: gatorade
    contents: sports drink
    color: blue
    position: [-0.40, 0.22, 0.11]
  - id: can-1
    category: energy drink
    brand: red bull
    position: [-0.30, 0.20, 0.07]
  - id: bar-1
    category: protein bar
    brand: clif
    position: [-0.18, 0.10, 0.01]
  - id: towel-1
    category: towel
    color: white
    position: [0.00, 0.15, 0.03]
  - id: deodorant-1
    category: deodorant
    brand: old spice
    position: [0.15, 0.20, 0.06]
  - id: earbuds-1
    category: earbuds
    brand: apple
    position: [0.22, 0.10, 0.02]
  - id: tub-1
    category: tub
    contents: protein powder
    flavor: chocolate
    position: [0.35, 0.25, 0.10]
  - id: shaker-1
    category: shaker bottle
    state: empty
    position: [0.45, 0.25, 0.10]
  - id: lock-1
    category: padlock
    position: [0.52, 0.10, 0.02]
  - id: band-1
    category: resistance band
    color: green
    position: [0.30, 0.05, 0.01]
  - id: banana-1
    category: banana
    position: [-0.10, 0.25, 0.02]
