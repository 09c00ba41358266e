name: g5b-cocktail-bar
batch: "grounding-r5b"
description: >
  A home bar counter with a bottle of Bacardi white rum, a bottle of Jameson
  whiskey, a bottle of Tanqueray gin, a can of Schweppes tonic water, a can
  of Coke, a small bowl of lime wedges, a cocktail shaker, a jigger, a bar
  spoon, a bottle of Angostura bitters, a glass full of ice, and a jar of
  maraschino cherries.
requests:
  - text: "Pour me something strong, any liquor's fine."
    kind: category
    targets: [bottle-1, bottle-2, bottle-3]
    why: "Rum, whiskey and gin are liquors; bitters are not drunk on their own."
  - text: "Is there any Smirnoff back there?"
    kind: brand
    targets: []
    why: "There is no Smirnoff, or any vodka, on the bar."
  - text: "What's carbonated?"
    kind: property
    targets: [can-1, can-2]
  - text: "I'm the designated driver tonight, so what can I have?"
    kind: need
    targets: [can-1, can-2]
    why: "Tonic and Coke are the only drinks without alcohol."
  - text: "Any spirit but the whiskey."
    kind: negation
    targets: [bottle-1, bottle-3]
  - text: "A cherry or a lime for the garnish, either works."
    kind: alternative
    targets: [jar-1, bowl-1]
  - text: "Gimme something to measure out a shot."
    kind: use
    targets: [jigger-1]
  - text: "A clear spirit that isn't the Tanqueray."
    kind: combined
    targets: [bottle-1]
    why: "White rum and gin are the clear spirits; whiskey is brown."
objects:
  - id: bottle-1
    category: bottle
    contents: white rum
    brand: bacardi
    position: [-0.40, 0.55, 0.15]
  - id: bottle-2
    category: bottle
    contents: whiskey
    brand: jameson
    position: [-0.28, 0.58, 0.15]
  - id: bottle-3
    category: bottle
    contents: gin
    brand: tanqueray
    position: [-0.16, 0.56, 0.15]
  - id: can-1
    category: can
    contents: tonic water
    brand: schweppes
    position: [0.05, 0.50, 0.06]
  - id: can-2
    category: can
    contents: cola
    brand: coca-cola
    position: [0.14, 0.52, 0.06]
  - id: bowl-1
    category: bowl
    contents: lime wedges
    size: small
    position: [0.25, 0.30, 0.03]
  - id: shaker-1
    category: cocktail shaker
    position: [0.40, 0.45, 0.12]
  - id: jigger-1
    category: jigger
    position: [0.30, 0.15, 0.03]
  - id: spoon-1
    category: bar spoon
    position: [0.10, 0.15, 0.005]
  - id: bottle-4
    category: bottle
    contents: bitters
    brand: angostura
    position: [-0.05, 0.60, 0.08]
  - id: glass-1
    category: glass
    contents: ice
    position: [-0.10, 0.25, 0.05]
  - id: jar-1
    category: jar
    contents: maraschino cherries
    position: [0.42, 0.25, 0.05]
