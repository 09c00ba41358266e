name: g9a-bar-cart
batch: "grounding-r9a"
description: >
  A bar cart with a bottle of Jameson whiskey, a bottle of Gordon's gin, a
  bottle of Schweppes tonic water, a can of Coke Zero, a bowl of lemon wedges,
  an ice bucket full of ice, a cocktail shaker, two empty tumblers, a jar of
  cocktail olives, and a corkscrew.
requests:
  - text: a spirit
    kind: category
    targets: [whiskey-1, gin-1]
  - text: I'd like a G and T, start me off with the mixer
    kind: need
    targets: [tonic-1]
  - text: pour me a Jameson
    kind: brand
    targets: [whiskey-1]
  - text: a mixer without any sugar in it
    kind: combined
    targets: [can-1]
    why: Coke Zero is sugar free; ordinary tonic water is sweetened
  - text: something to open a wine bottle with
    kind: use
    targets: [corkscrew-1]
  - text: anything sour
    kind: property
    targets: [bowl-1, lemon-1]
  - text: either the whiskey or the gin, whichever's nearest
    kind: alternative
    targets: [whiskey-1, gin-1]
objects:
  - {id: whiskey-1, category: bottle, brand: jameson, contents: whiskey, position: [-0.30, 0.30, 0.15]}
  - {id: gin-1, category: bottle, brand: gordon's, contents: gin, position: [-0.20, 0.32, 0.15]}
  - {id: tonic-1, category: bottle, brand: schweppes, contents: tonic water, position: [-0.10, 0.30, 0.10]}
  - {id: can-1, category: can, brand: coke zero, contents: cola, position: [0.00, 0.28, 0.06]}
  - {id: bowl-1, category: bowl, contents: lemon wedges, position: [0.10, 0.20, 0.03]}
  - {id: lemon-1, category: lemon wedge, in: bowl-1, position: [0.10, 0.20, 0.04]}
  - {id: bucket-1, category: ice bucket, contents: ice, position: [0.20, 0.35, 0.10]}
  - {id: shaker-1, category: cocktail shaker, position: [0.30, 0.30, 0.10]}
  - {id: tumbler-1, category: tumbler, state: empty, position: [0.35, 0.15, 0.05]}
  - {id: tumbler-2, category: tumbler, state: empty, position: [0.40, 0.18, 0.05]}
  - {id: olives-1, category: jar, contents: olives, position: [0.45, 0.30, 0.05]}
  - {id: corkscrew-1, category: corkscrew, position: [0.50, 0.20, 0.01]}
