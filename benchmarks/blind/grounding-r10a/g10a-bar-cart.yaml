name: g10a-bar-cart
batch: "grounding-r10a"
description: >
  A bar cart holds a bottle of Jack Daniel's, a bottle of Tanqueray gin, a
  bottle of Schweppes tonic water, two cans of Coca-Cola, a lime, a cocktail
  shaker, a jigger, an ice bucket full of ice, two empty tumblers, and a
  martini glass with an olive in it.
requests:
  - text: Could you hand me the whiskey?
    kind: category
    targets: [bottle-1]
  - text: Pass me the Tanqueray.
    kind: brand
    targets: [bottle-2]
  - text: I'm driving later, so nothing strong for me.
    kind: need
    targets: [bottle-3, can-1, can-2]
    why: the tonic and the Cokes are the non-alcoholic drinks
  - text: I need something to measure out a shot.
    kind: use
    targets: [jigger-1]
  - text: Anything bubbly?
    kind: property
    targets: [bottle-3, can-1, can-2]
  - text: A glass that isn't a tumbler.
    kind: negation
    targets: [glass-3]
  - text: Gin or whiskey, surprise me.
    kind: alternative
    targets: [bottle-1, bottle-2]
  - text: Something fizzy without caffeine.
    kind: combined
    targets: [bottle-3]
    why: tonic water is fizzy and caffeine-free; Coca-Cola has caffeine
objects:
  - id: bottle-1
    category: bottle
    brand: "jack daniel's"
    contents: whiskey
    position: [-0.40, 0.45, 0.14]
  - id: bottle-2
    category: bottle
    brand: tanqueray
    contents: gin
    position: [-0.30, 0.45, 0.14]
  - id: bottle-3
    category: bottle
    brand: schweppes
    contents: tonic water
    position: [-0.20, 0.45, 0.12]
  - id: can-1
    category: can
    brand: coca-cola
    contents: cola
    position: [-0.10, 0.30, 0.06]
  - id: can-2
    category: can
    brand: coca-cola
    contents: cola
    position: [-0.04, 0.30, 0.06]
  - id: lime-1
    category: lime
    position: [0.05, 0.20, 0.03]
  - id: shaker-1
    category: cocktail shaker
    position: [0.15, 0.40, 0.11]
  - id: jigger-1
    category: jigger
    position: [0.22, 0.25, 0.03]
  - id: bucket-1
    category: ice bucket
    contents: ice
    position: [0.35, 0.45, 0.09]
  - id: glass-1
    category: tumbler
    state: empty
    position: [0.30, 0.18, 0.05]
  - id: glass-2
    category: tumbler
    state: empty
    position: [0.38, 0.18, 0.05]
  - id: glass-3
    category: martini glass
    position: [0.48, 0.25, 0.08]
  - id: olive-1
    category: olive
    in: glass-3
    position: [0.48, 0.25, 0.10]
