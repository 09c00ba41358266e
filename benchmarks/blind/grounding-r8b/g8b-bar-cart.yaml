name: g8b-bar-cart
batch: "grounding-r8b"
description: >
  A bar cart with a bottle of Absolut vodka, a bottle of Tanqueray gin, a
  bottle of Jameson whiskey, a bottle of Schweppes tonic water, a can of Coke
  Zero, a steel cocktail shaker, an ice bucket full of ice, an empty tumbler
  and an empty martini glass, a small bowl of lime wedges, a jar of maraschino
  cherries, a bottle opener and a jigger.
requests:
  - text: "Is there a beer on there?"
    kind: category
    targets: []
    why: There are spirits, tonic and a cola, but no beer.
  - text: "Something to mix it with, nothing alcoholic."
    kind: combined
    targets: [bottle-4, can-1]
    why: The tonic and the Coke Zero are the alcohol-free mixers.
  - text: "A bottle of the hard stuff, anything but the Jameson, I'm not a whiskey person."
    kind: negation
    targets: [bottle-1, bottle-2]
  - text: "Pass me a garnish for this."
    kind: category
    targets: [bowl-1, jar-1]
  - text: "The Tanqueray or the Absolut."
    kind: alternative
    targets: [bottle-2, bottle-1]
  - text: "I want something sour to cut the sweetness."
    kind: property
    targets: [bowl-1]
  - text: "What do I measure a shot out with?"
    kind: use
    targets: [jigger-1]
  - text: "My drink's gone warm already."
    kind: need
    targets: [bucket-1]
objects:
  - id: bottle-1
    category: bottle
    brand: absolut
    contents: vodka
    position: [-0.30, 0.30, 0.15]
  - id: bottle-2
    category: bottle
    brand: tanqueray
    contents: gin
    position: [-0.20, 0.32, 0.15]
  - id: bottle-3
    category: bottle
    brand: jameson
    contents: whiskey
    position: [-0.10, 0.34, 0.15]
  - id: bottle-4
    category: bottle
    brand: schweppes
    contents: tonic water
    position: [0.00, 0.30, 0.12]
  - id: can-1
    category: can
    brand: coca-cola
    kind: coke zero
    contents: cola
    position: [0.08, 0.25, 0.06]
  - id: shaker-1
    category: cocktail shaker
    material: steel
    position: [0.20, 0.30, 0.10]
  - id: bucket-1
    category: ice bucket
    contents: ice
    position: [0.35, 0.35, 0.10]
  - id: glass-1
    category: tumbler
    state: empty
    position: [0.15, 0.10, 0.05]
  - id: glass-2
    category: martini glass
    state: empty
    position: [0.25, 0.10, 0.08]
  - id: bowl-1
    category: bowl
    contents: lime wedges
    position: [-0.05, 0.10, 0.03]
  - id: jar-1
    category: jar
    contents: maraschino cherries
    position: [-0.15, 0.10, 0.05]
  - id: opener-1
    category: bottle opener
    position: [-0.28, 0.08, 0.01]
  - id: jigger-1
    category: jigger
    position: [0.38, 0.08, 0.03]
