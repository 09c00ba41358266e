name: g5b-hotel-minibar
batch: "grounding-r5b"
description: >
  A hotel minibar tray with a can of Heineken, a mini bottle of Absolut
  vodka, a bottle of Evian water, a bottle of San Pellegrino sparkling
  water, a can of Red Bull, a Toblerone bar, a can of Pringles, a bag of
  salted cashews, two glass tumblers, a bottle opener, and a small bottle of
  Coca-Cola.
requests:
  - text: "Is there a beer in there?"
    kind: category
    targets: [can-1]
  - text: "I'll take the Pellegrino."
    kind: brand
    targets: [bottle-3]
  - text: "Anything salty?"
    kind: property
    targets: [can-3, bag-1]
  - text: "I've got a presentation to finish tonight and I'm fading fast."
    kind: need
    targets: [can-2, bottle-4]
    why: "Red Bull and Coca-Cola both have caffeine."
  - text: "Water, but not the bubbly one."
    kind: negation
    targets: [bottle-2]
  - text: "Something alcoholic that isn't beer."
    kind: combined
    targets: [bottle-1]
  - text: "How much do they charge for that chocolate? Eh, whatever, hand it over."
    kind: reference
    targets: [bar-1]
  - text: "Evian or Pellegrino, either one."
    kind: alternative
    targets: [bottle-2, bottle-3]
objects:
  - id: can-1
    category: can
    contents: beer
    brand: heineken
    position: [-0.20, 0.25, 0.06]
  - id: bottle-1
    category: bottle
    contents: vodka
    brand: absolut
    size: mini
    position: [-0.10, 0.20, 0.05]
  - id: bottle-2
    category: bottle
    contents: water
    brand: evian
    position: [0.00, 0.30, 0.10]
  - id: bottle-3
    category: bottle
    contents: sparkling water
    brand: san pellegrino
    position: [0.08, 0.30, 0.10]
  - id: can-2
    category: can
    contents: energy drink
    brand: red bull
    position: [0.18, 0.25, 0.06]
  - id: bar-1
    category: chocolate bar
    brand: toblerone
    position: [-0.15, 0.10, 0.02]
  - id: can-3
    category: can
    contents: chips
    brand: pringles
    position: [0.25, 0.15, 0.12]
  - id: bag-1
    category: bag
    contents: cashews
    flavor: salted
    position: [0.05, 0.10, 0.02]
  - id: tumbler-1
    category: tumbler
    material: glass
    position: [-0.25, 0.40, 0.05]
  - id: tumbler-2
    category: tumbler
    material: glass
    position: [-0.15, 0.42, 0.05]
  - id: opener-1
    category: bottle opener
    position: [0.30, 0.40, 0.005]
  - id: bottle-4
    category: bottle
    contents: cola
    brand: coca-cola
    size: small
    position: [0.18, 0.40, 0.07]
