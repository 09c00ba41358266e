name: g4a-bar-cart
batch: "grounding-r4a"
description: >
  A bar cart with a bottle of Jack Daniel's, a bottle of Bombay Sapphire gin,
  two cans of Schweppes tonic water, a can of Coke, a lemon, a lime, a
  cocktail shaker, a bottle opener, an ice bucket full of ice, two empty
  tumblers and a jar of maraschino cherries.
requests:
  - text: what have we got for mixers? hand me one
    kind: category
    targets: [can-1, can-2, can-3]
    why: tonic water and Coke are both mixers
  - text: any spirit apart from the whiskey?
    kind: negation
    targets: [bottle-2]
  - text: something sour to go in this
    kind: property
    targets: [lemon-1, lime-1]
  - text: vodka or rum, I'm not picky
    kind: alternative
    targets: []
    why: the only spirits are whiskey and gin
  - text: my drink's gone warm
    kind: need
    targets: [bucket-1]
  - text: where's the Jack?
    kind: brand
    targets: [bottle-1]
  - text: a citrus fruit that isn't yellow
    kind: combined
    targets: [lime-1]
  - text: need something to pop the cap off this beer
    kind: use
    targets: [opener-1]
objects:
  - id: bottle-1
    category: bottle
    brand: jack daniel's
    contents: whiskey
    position: [-0.30, 0.35, 0.15]
  - id: bottle-2
    category: bottle
    brand: bombay sapphire
    contents: gin
    position: [-0.18, 0.36, 0.15]
  - id: can-1
    category: can
    brand: schweppes
    contents: tonic water
    position: [-0.05, 0.30, 0.06]
  - id: can-2
    category: can
    brand: schweppes
    contents: tonic water
    position: [0.02, 0.30, 0.06]
  - id: can-3
    category: can
    brand: coca-cola
    contents: cola
    position: [0.10, 0.32, 0.06]
  - id: lemon-1
    category: lemon
    position: [0.22, 0.15, 0.03]
  - id: lime-1
    category: lime
    position: [0.28, 0.15, 0.03]
  - id: shaker-1
    category: cocktail shaker
    position: [0.35, 0.38, 0.10]
  - id: opener-1
    category: bottle opener
    position: [0.15, 0.08, 0.01]
  - id: bucket-1
    category: ice bucket
    contents: ice
    position: [-0.35, 0.12, 0.10]
  - id: glass-1
    category: tumbler
    state: empty
    position: [-0.15, 0.10, 0.05]
  - id: glass-2
    category: tumbler
    state: empty
    position: [-0.05, 0.10, 0.05]
  - id: jar-1
    category: jar
    contents: maraschino cherries
    position: [0.40, 0.20, 0.06]
