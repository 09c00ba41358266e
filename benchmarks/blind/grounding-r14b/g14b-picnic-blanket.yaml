name: g14b-picnic-blanket
batch: "grounding-r14b"
description: >
  A picnic blanket spread out on the grass with a thermos of iced tea, two cans
  of Sprite, a bottle of Evian water, a bag of Lay's potato chips, a tub of
  hummus, a packet of carrot sticks, a bunch of grapes, a sandwich wrapped in
  foil, a bottle of sunscreen, a can of bug spray, and a bottle opener.
requests:
  - text: "The mosquitoes are eating me alive out here."
    kind: need
    targets: [can-3]
  - text: "Toss me a Sprite, would you?"
    kind: brand
    targets: [can-1, can-2]
  - text: "I want something crunchy."
    kind: property
    targets: [bag-1, packet-1]
    why: "Potato chips and raw carrot sticks are both crunchy."
  - text: "Are there any vegetables?"
    kind: category
    targets: [packet-1]
  - text: "Pass me some food, not the chips though."
    kind: negation
    targets: [tub-1, packet-1, grapes-1, sandwich-1]
  - text: "What can I dip these carrots in?"
    kind: use
    targets: [tub-1]
  - text: "That thing wrapped in foil, is that mine? Pass it over."
    kind: reference
    targets: [sandwich-1]
  - text: "A drink with no caffeine and no bubbles."
    kind: combined
    targets: [bottle-1]
    why: "Sprite is fizzy and iced tea usually has caffeine; Evian is still water."
objects:
  - id: thermos-1
    category: thermos
    contents: iced tea
    position: [-0.50, 0.40, 0.13]
  - id: can-1
    category: can
    brand: sprite
    contents: lemon-lime soda
    position: [-0.38, 0.30, 0.06]
  - id: can-2
    category: can
    brand: sprite
    contents: lemon-lime soda
    position: [-0.31, 0.33, 0.06]
  - id: bottle-1
    category: bottle
    brand: evian
    contents: water
    position: [-0.20, 0.50, 0.12]
  - id: bag-1
    category: bag
    brand: lay's
    contents: potato chips
    position: [-0.05, 0.25, 0.04]
  - id: tub-1
    category: tub
    contents: hummus
    position: [0.08, 0.30, 0.03]
  - id: packet-1
    category: packet
    contents: carrot sticks
    position: [0.16, 0.28, 0.02]
  - id: grapes-1
    category: grapes
    position: [0.26, 0.35, 0.04]
  - id: sandwich-1
    category: sandwich
    wrapping: foil
    position: [0.36, 0.20, 0.03]
  - id: bottle-2
    category: bottle
    contents: sunscreen
    position: [0.45, 0.55, 0.08]
  - id: can-3
    category: can
    contents: bug spray
    position: [0.52, 0.45, 0.09]
  - id: bottle-opener-1
    category: bottle opener
    position: [0.00, 0.55, 0.01]
