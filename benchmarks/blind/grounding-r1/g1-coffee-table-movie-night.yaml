name: g1-coffee-table-movie-night
batch: grounding-r1
description: >-
  Movie night on the coffee table: a big bowl of popcorn, a bag of M&M's, a box of Sour Patch
  Kids, a can of Pepsi, a can of Sprite, a bottle of peach Snapple iced tea, the TV remote,
  a folded fleece blanket and a box of tissues. The remote is lying right next to the popcorn.
requests:
- text: I'm cold
  targets: [blanket-1]
  kind: need
- text: something with caffeine
  targets: [pepsi-1, snapple-1]
  kind: property
  why: >-
    Snapple iced tea is made from tea and has some caffeine; the trace in M&M chocolate does
    not count for most people
- text: some candy
  targets: [mms-1, sourpatch-1]
  kind: category
- text: a soda that isn't a cola
  targets: [sprite-1]
  kind: negation
- text: the thing next to the popcorn
  targets: [remote-1]
  kind: reference
objects:
- id: popcorn-1
  category: bowl
  position: [0.0, 0.45, 0.05]
  contents: popcorn
  size: big
- id: remote-1
  category: remote
  position: [0.16, 0.4, 0.01]
  kind: tv
- id: mms-1
  category: bag
  position: [-0.3, 0.2, 0.05]
  brand: m&m's
- id: sourpatch-1
  category: box
  position: [-0.45, 0.4, 0.05]
  brand: sour patch kids
- id: pepsi-1
  category: can
  position: [0.35, 0.6, 0.06]
  brand: pepsi
- id: sprite-1
  category: can
  position: [0.48, 0.6, 0.06]
  brand: sprite
- id: snapple-1
  category: bottle
  position: [0.45, 0.25, 0.1]
  brand: snapple
  contents: iced tea
  flavor: peach
- id: blanket-1
  category: blanket
  position: [-0.35, 0.62, 0.04]
  material: fleece
  state: folded
- id: tissues-1
  category: box
  position: [0.2, 0.15, 0.05]
  contents: tissues
