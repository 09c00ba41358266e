name: g14b-bar-cart
batch: "grounding-r14b"
description: >
  A bar cart holding a bottle of Jack Daniel's whiskey, a bottle of Bombay
  Sapphire gin, a bottle of Schweppes tonic water, a small bottle of Angostura
  bitters, a can of Coke Zero, a cocktail shaker, a jigger, two rocks glasses,
  a bowl of lime wedges, an ice bucket full of ice, and a corkscrew.
requests:
  - text: "Pass the Jack."
    kind: brand
    targets: [bottle-1]
  - text: "I want something bitter."
    kind: property
    targets: [bottle-4, bottle-3]
    why: "Angostura bitters, and tonic water is bitter from quinine."
  - text: "Pour me a spirit, anything but the whiskey."
    kind: negation
    targets: [bottle-2]
  - text: "Ugh, my drink's gone warm."
    kind: need
    targets: [ice-bucket-1]
  - text: "What can I get a wine cork out with?"
    kind: use
    targets: [corkscrew-1]
  - text: "Do we have any vodka?"
    kind: category
    targets: []
    why: "The only spirits are whiskey and gin."
  - text: "A mixer without any sugar."
    kind: combined
    targets: [can-1]
    why: "Coke Zero is sugar-free; regular tonic water contains sugar."
  - text: "Gin or whiskey, surprise me."
    kind: alternative
    targets: [bottle-1, bottle-2]
objects:
  - id: bottle-1
    category: bottle
    brand: jack daniel's
    contents: whiskey
    position: [-0.35, 0.40, 0.15]
  - id: bottle-2
    category: bottle
    brand: bombay sapphire
    contents: gin
    position: [-0.25, 0.42, 0.15]
  - id: bottle-3
    category: bottle
    brand: schweppes
    contents: tonic water
    position: [-0.15, 0.40, 0.12]
  - id: bottle-4
    category: bottle
    brand: angostura
    contents: bitters
    size: small
    position: [-0.07, 0.38, 0.07]
  - id: can-1
    category: can
    brand: coke zero
    contents: cola
    position: [0.02, 0.35, 0.06]
  - id: shaker-1
    category: cocktail shaker
    position: [0.12, 0.40, 0.11]
  - id: jigger-1
    category: jigger
    position: [0.18, 0.25, 0.03]
  - id: glass-1
    category: rocks glass
    position: [0.28, 0.22, 0.05]
  - id: glass-2
    category: rocks glass
    position: [0.36, 0.22, 0.05]
  - id: bowl-1
    category: bowl
    contents: lime wedges
    position: [0.30, 0.40, 0.03]
  - id: ice-bucket-1
    category: ice bucket
    contents: ice
    position: [0.45, 0.40, 0.10]
  - id: corkscrew-1
    category: corkscrew
    position: [-0.40, 0.20, 0.01]
