name: g13b-coffee-table
batch: "grounding-r13b"
description: >
  A living-room coffee table holds a bowl of popcorn, a bag of M&M's, a bottle
  of Coke Zero, a can of lime LaCroix, a glass of orange juice, a TV remote, an
  Xbox controller, a magazine, a lit scented candle, a coaster, and a box of
  tissues.
requests:
  - text: "Got anything bubbly?"
    kind: property
    targets: [bottle-1, can-1]
  - text: "My nose won't stop running."
    kind: need
    targets: [box-1]
  - text: "I could go for a snack."
    kind: category
    targets: [bowl-1, bag-1]
  - text: "That candle's been burning for hours, bring it here so I can blow it out."
    kind: reference
    targets: [candle-1]
  - text: "Chips or popcorn, I'm easy."
    kind: alternative
    targets: [bowl-1]
  - text: "A sugar-free drink with a bit of fruit flavor."
    kind: combined
    targets: [can-1]
    why: "LaCroix is unsweetened and lime-flavored; Coke Zero is sugar-free but not fruity."
  - text: "Where's the PlayStation controller?"
    kind: brand
    targets: []
    why: "The only controller is an Xbox one."
objects:
  - id: bowl-1
    category: bowl
    contents: popcorn
    position: [-0.30, 0.30, 0.05]
  - id: bag-1
    category: bag
    brand: "m&m's"
    contents: candy
    position: [-0.15, 0.25, 0.03]
  - id: bottle-1
    category: bottle
    brand: coke zero
    contents: cola
    position: [0.00, 0.35, 0.12]
  - id: can-1
    category: can
    brand: lacroix
    contents: sparkling water
    flavor: lime
    position: [0.10, 0.30, 0.06]
  - id: glass-1
    category: glass
    contents: orange juice
    position: [0.20, 0.20, 0.06]
  - id: remote-1
    category: remote
    kind: tv remote
    position: [-0.40, 0.10, 0.01]
  - id: controller-1
    category: game controller
    brand: xbox
    position: [-0.20, 0.08, 0.02]
  - id: magazine-1
    category: magazine
    position: [0.35, 0.45, 0.005]
  - id: candle-1
    category: candle
    kind: scented
    state: lit
    position: [0.45, 0.50, 0.05]
  - id: coaster-1
    category: coaster
    position: [0.20, 0.35, 0.005]
  - id: box-1
    category: box
    contents: tissues
    position: [0.50, 0.20, 0.06]
