name: g13b-bar-cart
batch: "grounding-r13b"
description: >
  A bar cart holds a bottle of Jack Daniel's whiskey, a bottle of Bombay
  Sapphire gin, a bottle of Absolut vodka, a can of Schweppes tonic water, a
  can of Canada Dry ginger ale, a small bowl with two limes in it, a cocktail
  shaker, a jigger, an ice bucket full of ice, two empty rocks glasses, and a
  bottle opener.
requests:
  - text: "Pass me a bottle of liquor, any of them."
    kind: category
    targets: [bottle-1, bottle-2, bottle-3]
  - text: "Is that the Jack? Hand it here."
    kind: brand
    targets: [bottle-1]
  - text: "Anything carbonated on there?"
    kind: property
    targets: [can-1, can-2]
  - text: "My gin and tonic needs a little zing."
    kind: need
    targets: [lime-1, lime-2]
  - text: "A mixer that isn't tonic."
    kind: negation
    targets: [can-2]
  - text: "What can I measure out a proper shot with?"
    kind: use
    targets: [jigger-1]
  - text: "Rum or tequila, I'm not picky."
    kind: alternative
    targets: []
    why: "There is whiskey, gin and vodka, but no rum or tequila."
  - text: "A clear spirit that isn't gin."
    kind: combined
    targets: [bottle-3]
    why: "Vodka is clear; whiskey is not."
objects:
  - id: bottle-1
    category: bottle
    brand: "jack daniel's"
    contents: whiskey
    position: [-0.35, 0.30, 0.15]
  - id: bottle-2
    category: bottle
    brand: bombay sapphire
    contents: gin
    position: [-0.25, 0.32, 0.15]
  - id: bottle-3
    category: bottle
    brand: absolut
    contents: vodka
    position: [-0.15, 0.31, 0.15]
  - id: can-1
    category: can
    brand: schweppes
    contents: tonic water
    position: [0.00, 0.25, 0.06]
  - id: can-2
    category: can
    brand: canada dry
    contents: ginger ale
    position: [0.08, 0.25, 0.06]
  - id: bowl-1
    category: bowl
    size: small
    position: [0.20, 0.15, 0.03]
  - id: lime-1
    category: lime
    position: [0.19, 0.15, 0.04]
    in: bowl-1
  - id: lime-2
    category: lime
    position: [0.21, 0.15, 0.04]
    in: bowl-1
  - id: shaker-1
    category: cocktail shaker
    position: [0.30, 0.35, 0.11]
  - id: jigger-1
    category: jigger
    position: [0.38, 0.15, 0.03]
  - id: bucket-1
    category: ice bucket
    contents: ice
    position: [0.10, 0.45, 0.10]
  - id: glass-1
    category: rocks glass
    state: empty
    position: [-0.10, 0.10, 0.04]
  - id: glass-2
    category: rocks glass
    state: empty
    position: [-0.02, 0.10, 0.04]
  - id: opener-1
    category: bottle opener
    position: [0.45, 0.10, 0.01]
