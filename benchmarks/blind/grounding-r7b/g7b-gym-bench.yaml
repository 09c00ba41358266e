name: g7b-gym-bench
batch: "grounding-r7b"
description: >
  A bench in a gym locker room. There's a black Hydro Flask of water, a
  lemon-lime Gatorade, a can of Monster energy drink, a white towel, a Quest
  protein bar, a banana, a pair of Beats headphones, a padlock, a stick of
  Degree deodorant, a shaker bottle of protein shake and a red resistance band.
requests:
  - text: "I'm absolutely drenched in sweat."
    kind: need
    targets: [towel-1, deodorant-1]
  - text: "Have you seen my AirPods?"
    kind: brand
    targets: []
    why: "The only headphones are Beats, not AirPods."
  - text: "Something with electrolytes in it."
    kind: property
    targets: [bottle-2]
  - text: "I could really use a drink."
    kind: category
    targets: [bottle-1, bottle-2, can-1, shaker-1]
  - text: "Something with protein that I don't have to drink."
    kind: combined
    targets: [bar-1]
  - text: "The banana or the Quest bar, I'm not fussy."
    kind: alternative
    targets: [banana-1, bar-1]
  - text: "That red stretchy thing, chuck it over."
    kind: reference
    targets: [band-1]
  - text: "A drink without caffeine."
    kind: negation
    targets: [bottle-1, bottle-2, shaker-1]
    why: "Only the Monster has caffeine."
objects:
  - id: bottle-1
    category: bottle
    brand: hydro flask
    contents: water
    color: black
    position: [-0.60, 0.20, 0.12]
  - id: bottle-2
    category: bottle
    brand: gatorade
    contents: sports drink
    flavor: lemon-lime
    position: [-0.50, 0.22, 0.11]
  - id: can-1
    category: can
    brand: monster
    contents: energy drink
    position: [-0.40, 0.20, 0.08]
  - id: towel-1
    category: towel
    color: white
    position: [-0.20, 0.18, 0.03]
  - id: bar-1
    category: protein bar
    brand: quest
    position: [0.00, 0.15, 0.01]
  - id: banana-1
    category: banana
    position: [0.08, 0.18, 0.02]
  - id: headphones-1
    category: headphones
    brand: beats
    position: [0.20, 0.20, 0.04]
  - id: padlock-1
    category: padlock
    position: [0.30, 0.15, 0.02]
  - id: deodorant-1
    category: deodorant
    brand: degree
    position: [0.38, 0.20, 0.06]
  - id: shaker-1
    category: shaker bottle
    contents: protein shake
    position: [0.48, 0.22, 0.10]
  - id: band-1
    category: resistance band
    color: red
    position: [0.60, 0.18, 0.01]
