name: g10b-bar-cart
batch: "grounding-r10b"
description: >
  A bar cart with a bottle of Jameson whiskey, a bottle of Tanqueray gin, a
  bottle of Bacardi rum, a bottle of Schweppes tonic water, a can of Coke, an
  ice bucket full of ice, a stainless steel cocktail shaker, two empty
  tumblers, a small bowl with two limes in it, a bottle opener and a little
  bottle of Angostura bitters.
requests:
  - text: "Grab me the Tanqueray."
    kind: brand
    targets: [bottle-2]
  - text: "I'm driving tonight, so what can I actually have?"
    kind: need
    targets: [bottle-4, can-1]
    why: the tonic and the Coke are the non-alcoholic drinks; the bitters are alcoholic.
  - text: "Something with a real kick to it."
    kind: property
    targets: [bottle-1, bottle-2, bottle-3]
    why: the spirits; bitters are used by the dash, not drunk.
  - text: "Something fizzy and non-alcoholic that isn't the Coke."
    kind: combined
    targets: [bottle-4]
  - text: "Anything to pop the cap off this beer?"
    kind: use
    targets: [opener-1]
  - text: "Could you hand me a glass?"
    kind: category
    targets: [glass-1, glass-2]
  - text: "Vodka or tequila, if there's any."
    kind: alternative
    targets: []
    why: the spirits are whiskey, gin and rum; no vodka or tequila.
  - text: "Those limes in the little bowl — pass me one."
    kind: reference
    targets: [lime-1, lime-2]
objects:
  - id: bottle-1
    category: bottle
    brand: jameson
    contents: whiskey
    position: [-0.45, 0.40, 0.15]
  - id: bottle-2
    category: bottle
    brand: tanqueray
    contents: gin
    position: [-0.35, 0.42, 0.15]
  - id: bottle-3
    category: bottle
    brand: bacardi
    contents: rum
    position: [-0.25, 0.40, 0.15]
  - id: bottle-4
    category: bottle
    brand: schweppes
    contents: tonic water
    position: [-0.10, 0.38, 0.12]
  - id: can-1
    category: can
    brand: coca-cola
    contents: cola
    position: [0.00, 0.30, 0.06]
  - id: bucket-1
    category: ice bucket
    contents: ice
    position: [0.20, 0.45, 0.10]
  - id: shaker-1
    category: cocktail shaker
    material: stainless steel
    position: [0.35, 0.40, 0.11]
  - id: glass-1
    category: tumbler
    state: empty
    position: [0.10, 0.10, 0.05]
  - id: glass-2
    category: tumbler
    state: empty
    position: [0.20, 0.10, 0.05]
  - id: bowl-1
    category: bowl
    position: [0.40, 0.15, 0.03]
  - id: lime-1
    category: lime
    position: [0.39, 0.15, 0.04]
    in: bowl-1
  - id: lime-2
    category: lime
    position: [0.42, 0.16, 0.04]
    in: bowl-1
  - id: opener-1
    category: bottle opener
    position: [-0.20, 0.10, 0.01]
  - id: bitters-1
    category: bottle
    brand: angostura
    contents: bitters
    position: [0.50, 0.35, 0.07]
