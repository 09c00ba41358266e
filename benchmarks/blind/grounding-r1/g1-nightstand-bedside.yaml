name: g1-nightstand-bedside
batch: grounding-r1
description: >-
  On the nightstand: a glass of water, a bottle of melatonin gummies, a pair of reading glasses,
  a paperback novel, an alarm clock, a phone charger, a tube of Burt's Bees lip balm, a box
  of tissues and an unlit lavender candle.
requests:
- text: I can't get to sleep
  targets: [melatonin-1]
  kind: need
  why: melatonin is the sleep aid; a book or the candle might help some people
- text: my lips are so chapped
  targets: [burts-1]
  kind: need
- text: something to read
  targets: [novel-1]
  kind: use
- text: something that smells nice
  targets: [candle-1]
  kind: property
- text: the Burt's Bees
  targets: [burts-1]
  kind: brand
objects:
- id: water-1
  category: glass
  position: [-0.498, 0.209, 0.06]
  contents: water
- id: melatonin-1
  category: bottle
  position: [-0.315, 0.211, 0.12]
  contents: melatonin gummies
- id: glasses-1
  category: reading glasses
  position: [-0.178, 0.194, 0.04]
- id: novel-1
  category: book
  position: [0.017, 0.172, 0.04]
  kind: paperback novel
- id: clock-1
  category: alarm clock
  position: [0.157, 0.202, 0.04]
- id: charger-1
  category: phone charger
  position: [0.326, 0.198, 0.04]
- id: burts-1
  category: lip balm
  position: [0.469, 0.218, 0.04]
  brand: burt's bees
  kind: tube
- id: tissues-1
  category: box
  position: [-0.475, 0.428, 0.07]
  contents: tissues
- id: candle-1
  category: candle
  position: [-0.311, 0.381, 0.04]
  scent: lavender
  state: unlit
