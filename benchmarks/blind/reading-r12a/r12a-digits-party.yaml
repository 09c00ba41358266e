name: r12a-digits-party
batch: "reading-r12a"
style: "digits"
description: >
  After the party the dining table has 7 clean paper cups in a stack and 3
  used ones scattered around, 2 large pizza boxes (1 is empty, the other still
  has 2 slices in it), a pair of candles, and 1 bottle of lemonade, half full.
requests:
  - text: a clean cup
    targets: [cup-1, cup-2, cup-3, cup-4, cup-5, cup-6, cup-7]
  - text: one of the used cups
    targets: [cup-8, cup-9, cup-10]
  - text: give me a slice of pizza
    targets: [slice-1, slice-2]
  - text: the empty pizza box
    targets: [box-2]
  - text: the lemonade
    targets: [bottle-1]
  - text: a candle
    targets: [candle-1, candle-2]
objects:
  - id: cup-1
    category: paper cup
    position: [-0.45, 0.5, 0.045]
    rests_on: table
    state: clean
  - id: cup-2
    category: paper cup
    position: [-0.45, 0.5, 0.057]
    rests_on: cup-1
    state: clean
  - id: cup-3
    category: paper cup
    position: [-0.45, 0.5, 0.069]
    rests_on: cup-2
    state: clean
  - id: cup-4
    category: paper cup
    position: [-0.45, 0.5, 0.081]
    rests_on: cup-3
    state: clean
  - id: cup-5
    category: paper cup
    position: [-0.45, 0.5, 0.093]
    rests_on: cup-4
    state: clean
  - id: cup-6
    category: paper cup
    position: [-0.45, 0.5, 0.105]
    rests_on: cup-5
    state: clean
  - id: cup-7
    category: paper cup
    position: [-0.45, 0.5, 0.117]
    rests_on: cup-6
    state: clean
  - id: cup-8
    category: paper cup
    position: [-0.2, 0.2, 0.045]
    state: used
  - id: cup-9
    category: paper cup
    position: [0.1, 0.1, 0.045]
    state: used
  - id: cup-10
    category: paper cup
    position: [0.45, 0.25, 0.045]
    state: used
  - id: box-1
    category: pizza box
    position: [0.0, 0.45, 0.02]
  - id: slice-1
    category: pizza slice
    position: [-0.05, 0.45, 0.02]
    in: box-1
  - id: slice-2
    category: pizza slice
    position: [0.05, 0.45, 0.02]
    in: box-1
  - id: box-2
    category: pizza box
    position: [0.35, 0.5, 0.02]
    state: empty
  - id: candle-1
    category: candle
    position: [-0.15, 0.7, 0.08]
  - id: candle-2
    category: candle
    position: [0.15, 0.7, 0.08]
  - id: bottle-1
    category: bottle
    position: [0.5, 0.65, 0.15]
    contents: lemonade
    state: half full
