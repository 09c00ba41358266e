name: g6a-bar-cart
batch: "grounding-r6a"
description: >
  A bar cart with a bottle of Tanqueray gin, a bottle of Jameson whiskey, a
  bottle of Absolut vodka, a bottle of Schweppes tonic water, a can of Canada
  Dry ginger ale, a cocktail shaker, a jigger, a small bowl with two limes in
  it, an ice bucket full of ice, an empty tumbler, an empty martini glass and
  a bottle opener.
requests:
  - text: Pour me a spirit. Any spirit.
    kind: category
    targets: [bottle-1, bottle-2, bottle-3]
  - text: I'll take the Jameson.
    kind: brand
    targets: [bottle-2]
  - text: Something bubbly to top this up with.
    kind: property
    targets: [bottle-4, can-1]
    why: Tonic water and ginger ale are the carbonated things.
  - text: Ugh, my drink's already gone warm.
    kind: need
    targets: [bucket-1]
  - text: I want to measure the shot properly this time.
    kind: use
    targets: [jigger-1]
  - text: A clear spirit, but not the gin.
    kind: combined
    targets: [bottle-3]
    why: Vodka is the other clear spirit; whiskey is brown.
  - text: Any whiskey other than the Jameson?
    kind: negation
    targets: []
    why: Jameson is the only whiskey on the cart.
  - text: A bit of lime or some ice for this, please.
    kind: alternative
    targets: [lime-1, lime-2, bucket-1]
objects:
  - id: bottle-1
    category: bottle
    brand: tanqueray
    contents: gin
    position: [-0.4, 0.4, 0.15]
  - id: bottle-2
    category: bottle
    brand: jameson
    contents: whiskey
    position: [-0.3, 0.42, 0.15]
  - id: bottle-3
    category: bottle
    brand: absolut
    contents: vodka
    position: [-0.2, 0.4, 0.15]
  - id: bottle-4
    category: bottle
    brand: schweppes
    contents: tonic water
    position: [-0.1, 0.38, 0.1]
  - id: can-1
    category: can
    brand: canada dry
    contents: ginger ale
    position: [0.0, 0.35, 0.06]
  - id: shaker-1
    category: cocktail shaker
    position: [0.1, 0.4, 0.12]
  - id: jigger-1
    category: jigger
    position: [0.15, 0.2, 0.03]
  - id: bowl-1
    category: bowl
    position: [0.3, 0.25, 0.03]
  - id: lime-1
    category: lime
    position: [0.29, 0.25, 0.04]
    in: bowl-1
  - id: lime-2
    category: lime
    position: [0.32, 0.26, 0.04]
    in: bowl-1
  - id: bucket-1
    category: ice bucket
    contents: ice
    position: [0.4, 0.45, 0.1]
  - id: glass-1
    category: glass
    kind: tumbler
    state: empty
    position: [-0.3, 0.15, 0.05]
  - id: glass-2
    category: glass
    kind: martini glass
    state: empty
    position: [-0.15, 0.15, 0.08]
  - id: opener-1
    category: bottle opener
    position: [0.5, 0.15, 0.01]
