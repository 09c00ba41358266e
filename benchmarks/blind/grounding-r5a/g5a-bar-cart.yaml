name: g5a-bar-cart
batch: "grounding-r5a"
description: >
  The bar cart has a bottle of Jack Daniel's, a bottle of Absolut vodka, a
  bottle of Bombay Sapphire gin, a bottle of Schweppes tonic water, a steel
  cocktail shaker, a jigger, an ice bucket full of ice, a small bowl of lime
  wedges, a corkscrew, two empty tumblers, and a jar of maraschino cherries.
requests:
  - text: "Pour me a whiskey?"
    kind: category
    targets: [bottle-1]
    why: Jack Daniel's is a Tennessee whiskey; the other spirits are vodka and gin.
  - text: "The Absolut, please."
    kind: brand
    targets: [bottle-2]
  - text: "I want something sour to squeeze in."
    kind: property
    targets: [bowl-1]
  - text: "I've got a bottle of red here I can't get open."
    kind: need
    targets: [corkscrew-1]
  - text: "I need something to measure out a shot."
    kind: use
    targets: [jigger-1]
  - text: "Vodka or gin, your call."
    kind: alternative
    targets: [bottle-2, bottle-3]
  - text: "A mixer with some bubbles in it."
    kind: combined
    targets: [bottle-4]
  - text: "Is there a beer anywhere on here?"
    kind: category
    targets: []
    why: There are spirits and tonic but no beer.
objects:
  - id: bottle-1
    category: bottle
    brand: jack daniel's
    contents: whiskey
    position: [-0.30, 0.35, 0.13]
  - id: bottle-2
    category: bottle
    brand: absolut
    contents: vodka
    position: [-0.20, 0.36, 0.14]
  - id: bottle-3
    category: bottle
    brand: bombay sapphire
    contents: gin
    position: [-0.10, 0.37, 0.14]
  - id: bottle-4
    category: bottle
    brand: schweppes
    contents: tonic water
    position: [0.00, 0.36, 0.11]
  - id: shaker-1
    category: cocktail shaker
    material: steel
    position: [0.12, 0.30, 0.11]
  - id: jigger-1
    category: jigger
    position: [0.20, 0.20, 0.03]
  - id: bucket-1
    category: ice bucket
    contents: ice
    position: [0.30, 0.40, 0.10]
  - id: bowl-1
    category: bowl
    contents: lime wedges
    position: [0.18, 0.12, 0.03]
  - id: corkscrew-1
    category: corkscrew
    position: [-0.25, 0.12, 0.01]
  - id: tumbler-1
    category: tumbler
    state: empty
    position: [0.05, 0.15, 0.05]
  - id: tumbler-2
    category: tumbler
    state: empty
    position: [-0.05, 0.15, 0.05]
  - id: jar-1
    category: jar
    contents: maraschino cherries
    position: [0.35, 0.15, 0.05]
