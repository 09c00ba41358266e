name: g11b-bar-cart
batch: "grounding-r11b"
description: >
  A bar cart with a bottle of Jack Daniel's, a bottle of Tanqueray gin, a
  bottle of Schweppes tonic water, a small bottle of Angostura bitters, a can
  of Diet Coke, an ice bucket full of ice, an empty rocks glass and an empty
  highball glass, a stainless steel cocktail shaker, a lime, a jar of Luxardo
  cherries, and a bottle opener.
requests:
  - text: "Pass me a mixer."
    kind: category
    targets: [bottle-3, can-1]
    why: "Tonic and cola are mixers; bitters are a flavouring, not a mixer."
  - text: "The Jack, please."
    kind: brand
    targets: [bottle-1]
  - text: "Anything sour I can squeeze into this?"
    kind: property
    targets: [lime-1]
  - text: "Ugh, my drink has gone all warm."
    kind: need
    targets: [bucket-1]
  - text: "Whiskey or gin, surprise me."
    kind: alternative
    targets: [bottle-1, bottle-2]
  - text: "What do I shake a martini in?"
    kind: use
    targets: [shaker-1]
  - text: "A glass, but not the tall one."
    kind: negation
    targets: [glass-1]
    why: "The highball is the tall glass."
  - text: "Something fizzy that isn't cola."
    kind: combined
    targets: [bottle-3]
    why: "Tonic water is fizzy; the Diet Coke is cola."
objects:
  - id: bottle-1
    category: bottle
    brand: "jack daniel's"
    contents: whiskey
    position: [-0.30, 0.40, 0.13]
  - id: bottle-2
    category: bottle
    brand: "tanqueray"
    contents: gin
    position: [-0.20, 0.42, 0.14]
  - id: bottle-3
    category: bottle
    brand: "schweppes"
    contents: tonic water
    position: [-0.10, 0.40, 0.11]
  - id: bottle-4
    category: bottle
    brand: "angostura"
    contents: bitters
    size: 1
    position: [0.00, 0.42, 0.07]
  - id: can-1
    category: can
    brand: "diet coke"
    contents: cola
    position: [0.10, 0.40, 0.06]
  - id: bucket-1
    category: ice bucket
    contents: ice
    position: [0.30, 0.40, 0.10]
  - id: glass-1
    category: rocks glass
    state: empty
    position: [-0.20, 0.15, 0.04]
  - id: glass-2
    category: highball glass
    state: empty
    position: [-0.10, 0.15, 0.07]
  - id: shaker-1
    category: cocktail shaker
    material: stainless steel
    position: [0.05, 0.18, 0.10]
  - id: lime-1
    category: lime
    position: [0.20, 0.15, 0.03]
  - id: jar-1
    category: jar
    brand: "luxardo"
    contents: cherries
    position: [0.30, 0.18, 0.05]
  - id: opener-1
    category: bottle opener
    position: [0.40, 0.12, 0.01]
