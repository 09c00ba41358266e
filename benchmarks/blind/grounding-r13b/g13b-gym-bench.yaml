name: g13b-gym-bench
batch: "grounding-r13b"
description: >
  A locker-room bench holds a bottle of blue Cool Blue Gatorade, a stainless
  steel Hydro Flask of ice water, a Clif bar, a sweaty towel, a pair of Beats
  headphones, a stick of Degree deodorant, a bottle of Head & Shoulders
  shampoo, a padlock, a jump rope, and a resistance band.
requests:
  - text: "I'm starving after that workout."
    kind: need
    targets: [bar-1]
  - text: "Anything cold?"
    kind: property
    targets: [flask-1]
  - text: "Have you seen my Beats?"
    kind: brand
    targets: [headphones-1]
  - text: "Something to drink that's not just plain water."
    kind: negation
    targets: [bottle-1]
  - text: "I sweated all over that, hand it here and I'll throw it in the wash."
    kind: reference
    targets: [towel-1]
  - text: "Grab me some workout gear to warm up with."
    kind: category
    targets: [rope-1, band-1]
  - text: "The blue drink with the electrolytes."
    kind: combined
    targets: [bottle-1]
  - text: "There's a blister coming up on my heel."
    kind: need
    targets: []
    why: "No bandage or blister plaster on the bench."
objects:
  - id: bottle-1
    category: bottle
    brand: gatorade
    contents: sports drink
    flavor: cool blue
    color: blue
    position: [-0.60, 0.15, 0.11]
  - id: flask-1
    category: water bottle
    brand: hydro flask
    material: stainless steel
    contents: ice water
    state: cold
    position: [-0.45, 0.15, 0.13]
  - id: bar-1
    category: energy bar
    brand: clif
    position: [-0.30, 0.10, 0.01]
  - id: towel-1
    category: towel
    state: sweaty
    position: [-0.10, 0.15, 0.03]
  - id: headphones-1
    category: headphones
    brand: beats
    position: [0.10, 0.12, 0.04]
  - id: deodorant-1
    category: deodorant
    brand: degree
    position: [0.25, 0.10, 0.06]
  - id: bottle-2
    category: bottle
    brand: head & shoulders
    contents: shampoo
    position: [0.35, 0.12, 0.10]
  - id: lock-1
    category: padlock
    position: [0.45, 0.08, 0.02]
  - id: rope-1
    category: jump rope
    position: [0.55, 0.15, 0.02]
  - id: band-1
    category: resistance band
    position: [0.65, 0.12, 0.01]
