name: g9a-living-room-coffee-table
batch: "grounding-r9a"
description: >
  A living-room coffee table with a bowl of popcorn, a bag of M&M's, two cans
  of Pepsi, a can of Diet Pepsi, a bottle of San Pellegrino, a games console
  controller, a TV remote, a coaster, a scented candle, and a stack of
  magazines.
requests:
  - text: a soft drink
    kind: category
    targets: [can-1, can-2, can-3, bottle-1]
    why: sparkling water counts for many people; generous
  - text: anything but the Pepsi
    kind: negation
    targets: [can-3, bottle-1, popcorn-1, mms-1, controller-1, remote-1, coaster-1, candle-1, magazines-1]
    why: Diet Pepsi is a different drink from plain Pepsi; everything else qualifies
  - text: a Pepsi, diet if there is one
    kind: combined
    targets: [can-3]
  - text: I've got a sweet tooth tonight
    kind: need
    targets: [mms-1, can-1, can-2]
  - text: popcorn or M&M's
    kind: alternative
    targets: [popcorn-1, mms-1]
  - text: something to put my drink down on
    kind: use
    targets: [coaster-1, magazines-1]
  - text: that fizzy water
    kind: reference
    targets: [bottle-1]
objects:
  - {id: popcorn-1, category: bowl, contents: popcorn, position: [-0.35, 0.30, 0.06]}
  - {id: mms-1, category: bag of sweets, brand: m&m's, position: [-0.20, 0.25, 0.02]}
  - {id: can-1, category: can, brand: pepsi, contents: cola, position: [-0.05, 0.35, 0.06]}
  - {id: can-2, category: can, brand: pepsi, contents: cola, position: [0.00, 0.38, 0.06]}
  - {id: can-3, category: can, brand: diet pepsi, contents: cola, position: [0.05, 0.35, 0.06]}
  - {id: bottle-1, category: bottle, brand: san pellegrino, contents: sparkling water, position: [0.15, 0.40, 0.12]}
  - {id: controller-1, category: game controller, position: [0.25, 0.15, 0.02]}
  - {id: remote-1, category: remote, position: [0.30, 0.20, 0.01]}
  - {id: coaster-1, category: coaster, position: [0.40, 0.25, 0.01]}
  - {id: candle-1, category: candle, kind: scented, position: [0.50, 0.40, 0.05]}
  - {id: magazines-1, category: magazine, state: stacked, position: [0.45, 0.10, 0.02]}
