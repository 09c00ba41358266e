name: g6b-bar-cart
batch: "grounding-r6b"
description: >
  The bar cart holds a bottle of Jameson whiskey, a bottle of Tanqueray gin, a
  bottle of Bacardi white rum, a bottle of Schweppes tonic water, a can of
  Coke, a small bowl of lime wedges, a cocktail shaker, a bottle opener, an ice
  bucket full of ice, a jar of maraschino cherries, an empty rocks glass and a
  bowl of peanuts.
requests:
  - text: "What have we got for a mixer?"
    kind: category
    targets: [bottle-4, can-1]
  - text: "A splash of the Jameson, please."
    kind: brand
    targets: [bottle-1]
  - text: "Any spirit except the whiskey."
    kind: negation
    targets: [bottle-2, bottle-3]
  - text: "I need something to get the cap off this beer."
    kind: use
    targets: [opener-1]
  - text: "Gin or vodka, I'm not picky."
    kind: alternative
    targets: [bottle-2]
    why: There is gin but no vodka.
  - text: "Ugh, my drink's gone lukewarm."
    kind: need
    targets: [bucket-1]
  - text: "A mixer with no alcohol and no caffeine."
    kind: combined
    targets: [bottle-4]
    why: Coke has caffeine; tonic water has neither.
objects:
  - id: bottle-1
    category: bottle
    brand: jameson
    contents: whiskey
    position: [-0.35, 0.30, 0.15]
  - id: bottle-2
    category: bottle
    brand: tanqueray
    contents: gin
    position: [-0.25, 0.32, 0.15]
  - id: bottle-3
    category: bottle
    brand: bacardi
    contents: white rum
    position: [-0.15, 0.30, 0.15]
  - id: bottle-4
    category: bottle
    brand: schweppes
    contents: tonic water
    position: [-0.05, 0.31, 0.12]
  - id: can-1
    category: can
    brand: coca-cola
    contents: cola
    position: [0.05, 0.25, 0.06]
  - id: bowl-1
    category: bowl
    contents: lime wedges
    position: [0.12, 0.12, 0.03]
  - id: shaker-1
    category: cocktail shaker
    position: [0.22, 0.30, 0.11]
  - id: opener-1
    category: bottle opener
    position: [0.20, 0.08, 0.01]
  - id: bucket-1
    category: ice bucket
    contents: ice
    position: [0.35, 0.35, 0.10]
  - id: jar-1
    category: jar
    contents: maraschino cherries
    position: [0.30, 0.12, 0.05]
  - id: glass-1
    category: rocks glass
    state: empty
    position: [0.42, 0.15, 0.04]
  - id: bowl-2
    category: bowl
    contents: peanuts
    position: [0.48, 0.30, 0.03]
