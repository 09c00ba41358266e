name: g13a-bar-cart
batch: "grounding-r13a"
description: >
  A bar cart with a bottle of Tanqueray gin, a bottle of Jack Daniel's, a
  bottle of Kraken dark rum, two cans of Schweppes tonic water, a small bottle
  of Angostura bitters, a glass bottle of Coca-Cola, a cocktail shaker, a
  jigger, a bowl with two limes in it, an ice bucket full of ice and an empty
  tumbler.
requests:
  - text: "Grab me one of the spirits."
    kind: category
    targets: [bottle-1, bottle-2, bottle-3]
  - text: "Pour me a finger of Jack, would you?"
    kind: brand
    targets: [bottle-2]
  - text: "Gin or rum — you choose."
    kind: alternative
    targets: [bottle-1, bottle-3]
  - text: "A mixer, but not the tonic."
    kind: negation
    targets: [bottle-5]
    why: "Coke is the other mixer; bitters are a dash, not a mixer"
  - text: "Anything sour back there?"
    kind: property
    targets: [lime-1, lime-2]
  - text: "Ugh, my drink's gone lukewarm."
    kind: need
    targets: [bucket-1]
  - text: "One of the darker spirits, but skip the whiskey."
    kind: combined
    targets: [bottle-3]
  - text: "Crack open a beer for me?"
    kind: category
    targets: []
    why: "there's no beer on the cart"
objects:
  - id: bottle-1
    category: bottle
    brand: tanqueray
    contents: gin
    position: [-0.35, 0.4, 0.15]
  - id: bottle-2
    category: bottle
    brand: jack daniel's
    contents: whiskey
    position: [-0.22, 0.42, 0.13]
  - id: bottle-3
    category: bottle
    brand: kraken
    contents: dark rum
    position: [-0.1, 0.4, 0.15]
  - id: can-1
    category: can
    brand: schweppes
    contents: tonic water
    position: [0.05, 0.3, 0.06]
  - id: can-2
    category: can
    brand: schweppes
    contents: tonic water
    position: [0.12, 0.3, 0.06]
  - id: bottle-4
    category: bottle
    brand: angostura
    contents: bitters
    size: small
    position: [0.2, 0.45, 0.07]
  - id: bottle-5
    category: bottle
    brand: coca-cola
    contents: cola
    material: glass
    position: [0.3, 0.42, 0.1]
  - id: shaker-1
    category: cocktail shaker
    position: [0.4, 0.55, 0.12]
  - id: jigger-1
    category: jigger
    position: [0.3, 0.2, 0.03]
  - id: bowl-1
    category: bowl
    position: [-0.4, 0.15, 0.03]
  - id: lime-1
    category: lime
    position: [-0.42, 0.15, 0.04]
    in: bowl-1
  - id: lime-2
    category: lime
    position: [-0.38, 0.16, 0.04]
    in: bowl-1
  - id: bucket-1
    category: ice bucket
    contents: ice
    position: [0.0, 0.6, 0.1]
  - id: tumbler-1
    category: tumbler
    state: empty
    position: [0.45, 0.2, 0.05]
