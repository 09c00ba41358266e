name: g14b-hotel-minibar
batch: "grounding-r14b"
description: >
  A hotel minibar tray on the desk with a bottle of Fiji water, a can of
  Heineken, a can of Red Bull, a mini bottle of Smirnoff vodka, a bag of M&M's,
  a Toblerone bar, a can of Pringles, a jar of mixed nuts, an empty ice bucket,
  a bottle opener, and two glass tumblers.
requests:
  - text: "I want something with a kick."
    kind: property
    targets: [can-1, can-2, bottle-2]
    why: "Beer and vodka have alcohol and Red Bull has caffeine."
  - text: "Is there a Coke in there?"
    kind: brand
    targets: []
    why: "There is no Coca-Cola in the minibar."
  - text: "Grab me some chocolate."
    kind: category
    targets: [bag-1, bar-1]
  - text: "A snack that isn't chocolate."
    kind: negation
    targets: [can-3, jar-1]
  - text: "I've got a 6am flight and I'm fading fast."
    kind: need
    targets: [can-2]
    why: "Red Bull's caffeine keeps you awake."
  - text: "A drink with no alcohol and no caffeine."
    kind: combined
    targets: [bottle-1]
  - text: "Beer or vodka, I'm not picky."
    kind: alternative
    targets: [can-1, bottle-2]
  - text: "That bucket's empty. Hand it to me and I'll go get ice."
    kind: reference
    targets: [ice-bucket-1]
objects:
  - id: bottle-1
    category: bottle
    brand: fiji
    contents: water
    position: [-0.40, 0.40, 0.12]
  - id: can-1
    category: can
    brand: heineken
    contents: beer
    position: [-0.30, 0.38, 0.06]
  - id: can-2
    category: can
    brand: red bull
    contents: energy drink
    position: [-0.22, 0.38, 0.06]
  - id: bottle-2
    category: bottle
    brand: smirnoff
    contents: vodka
    size: mini
    position: [-0.14, 0.36, 0.05]
  - id: bag-1
    category: bag
    brand: m&m's
    contents: chocolate candies
    position: [-0.02, 0.25, 0.02]
  - id: bar-1
    category: chocolate bar
    brand: toblerone
    position: [0.08, 0.22, 0.02]
  - id: can-3
    category: can
    brand: pringles
    contents: potato chips
    position: [0.18, 0.35, 0.10]
  - id: jar-1
    category: jar
    contents: mixed nuts
    position: [0.28, 0.30, 0.05]
  - id: ice-bucket-1
    category: ice bucket
    state: empty
    position: [0.40, 0.45, 0.10]
  - id: bottle-opener-1
    category: bottle opener
    position: [0.35, 0.15, 0.01]
  - id: glass-1
    category: tumbler
    material: glass
    position: [0.48, 0.25, 0.05]
  - id: glass-2
    category: tumbler
    material: glass
    position: [0.55, 0.25, 0.05]
