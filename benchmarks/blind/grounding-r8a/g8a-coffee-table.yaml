name: g8a-coffee-table
batch: "grounding-r8a"
description: >
  A living-room coffee table with the TV remote, a bowl of buttered popcorn, a
  can of Sprite sitting on a coaster, a can of Dr Pepper, a mug of hot
  chocolate topped with marshmallows, a bag of M&M's, a folded fleece blanket,
  a pair of AirPods in their case, and a magazine.
requests:
  - text: What do I change the channel with?
    kind: use
    targets: [remote-1]
  - text: Brr, it's freezing in here.
    kind: need
    targets: [blanket-1, mug-1]
    why: the blanket warms you up, and so would the hot chocolate
  - text: a soda, anything but the Sprite
    kind: negation
    targets: [can-2]
  - text: Is there a Pepsi?
    kind: brand
    targets: []
    why: the sodas are Sprite and Dr Pepper
  - text: The can on the coaster, can you pass it?
    kind: reference
    targets: [can-1]
  - text: Hand me a snack.
    kind: category
    targets: [bowl-1, bag-1]
  - text: The Sprite or the Dr Pepper, either works.
    kind: alternative
    targets: [can-1, can-2]
  - text: I want something hot and sweet.
    kind: combined
    targets: [mug-1]
objects:
  - {id: remote-1, category: remote, position: [-0.40, 0.20, 0.01]}
  - {id: bowl-1, category: bowl, contents: buttered popcorn, position: [0.00, 0.45, 0.06]}
  - {id: coaster-1, category: coaster, position: [0.30, 0.25, 0.005]}
  - {id: can-1, category: can, brand: sprite, contents: soda, rests_on: coaster-1, position: [0.30, 0.25, 0.07]}
  - {id: can-2, category: can, brand: dr pepper, contents: soda, position: [0.40, 0.30, 0.06]}
  - {id: mug-1, category: mug, contents: hot chocolate, topping: marshmallows, state: hot, position: [-0.15, 0.25, 0.05]}
  - {id: bag-1, category: bag, brand: m&m's, contents: chocolate candy, position: [0.15, 0.35, 0.03]}
  - {id: blanket-1, category: blanket, material: fleece, state: folded, position: [-0.50, 0.55, 0.05]}
  - {id: case-1, category: earbud case, position: [0.50, 0.50, 0.02]}
  - {id: airpods-1, category: earbuds, brand: airpods, in: case-1, position: [0.50, 0.50, 0.02]}
  - {id: magazine-1, category: magazine, position: [0.20, 0.60, 0.01]}
