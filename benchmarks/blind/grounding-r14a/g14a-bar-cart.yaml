name: g14a-bar-cart
batch: "grounding-r14a"
description: >
  The bar cart holds a bottle of Jack Daniel's, a blue bottle of Bombay
  Sapphire gin, a bottle of Grey Goose vodka, two cans of Schweppes tonic water,
  a small bottle of Angostura bitters and a bottle of Perrier. There is a jar of
  maraschino cherries, a bowl of lime wedges, a stainless steel cocktail
  shaker, a jigger, a corkscrew, and two rocks glasses, one with ice in it and
  one empty.
requests:
  - text: "Is there any rum back there?"
    kind: category
    targets: []
    why: the spirits are whiskey, gin and vodka
  - text: "The Jack, please."
    kind: brand
    targets: [bottle-1]
  - text: "I'm the one driving tonight, so what can I have?"
    kind: need
    targets: [can-1, can-2, bottle-5]
    why: the tonic and the Perrier are the drinks without alcohol
  - text: "Any of the spirits except the vodka"
    kind: negation
    targets: [bottle-1, bottle-2]
    why: bitters are a flavouring, not a spirit one pours a drink of
  - text: "Something to measure out a shot"
    kind: use
    targets: [jigger-1]
  - text: "A cherry or a lime to garnish this"
    kind: alternative
    targets: [jar-1, bowl-1]
  - text: "The one I just dropped the ice into"
    kind: reference
    targets: [glass-1]
  - text: "A clear spirit that isn't in a blue bottle"
    kind: combined
    targets: [bottle-3]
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
    color: blue
    position: [-0.25, 0.42, 0.15]
  - id: bottle-3
    category: bottle
    brand: grey goose
    contents: vodka
    position: [-0.15, 0.40, 0.16]
  - id: can-1
    category: can
    brand: schweppes
    contents: tonic water
    position: [-0.05, 0.30, 0.06]
  - id: can-2
    category: can
    brand: schweppes
    contents: tonic water
    position: [0.02, 0.30, 0.06]
  - id: bottle-4
    category: bottle
    brand: angostura
    contents: bitters
    size: 1
    position: [0.10, 0.35, 0.07]
  - id: bottle-5
    category: bottle
    brand: perrier
    contents: sparkling water
    position: [0.18, 0.40, 0.12]
  - id: jar-1
    category: jar
    contents: maraschino cherries
    position: [0.25, 0.20, 0.05]
  - id: bowl-1
    category: bowl
    contents: lime wedges
    position: [0.33, 0.22, 0.03]
  - id: shaker-1
    category: cocktail shaker
    material: stainless steel
    position: [0.40, 0.40, 0.11]
  - id: jigger-1
    category: jigger
    position: [0.38, 0.10, 0.03]
  - id: corkscrew-1
    category: corkscrew
    position: [0.45, 0.15, 0.01]
  - id: glass-1
    category: glass
    kind: rocks
    contents: ice
    position: [-0.20, 0.12, 0.05]
  - id: glass-2
    category: glass
    kind: rocks
    state: empty
    position: [-0.10, 0.12, 0.05]
