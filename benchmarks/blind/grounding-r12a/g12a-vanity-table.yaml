name: g12a-vanity-table
batch: "grounding-r12a"
description: >
  A vanity table: a red MAC lipstick, a pink Revlon lipstick, a Maybelline
  mascara, a makeup brush, a hairbrush, a hand mirror, a bottle of Garnier
  micellar water, a jar of cotton pads, a bottle of Chanel perfume, a can of
  Elnett hairspray, a tin of bobby pins and a bottle of red Essie nail polish.
requests:
  - text: "a lipstick, please"
    kind: category
    targets: [lipstick-1, lipstick-2]
  - text: "anything red?"
    kind: property
    targets: [lipstick-1, polish-1]
  - text: "I really need to get this makeup off before bed"
    kind: need
    targets: [micellar-1, pads-1]
  - text: "the lipstick that isn't red"
    kind: negation
    targets: [lipstick-2]
  - text: "that little tin, the one with the pins"
    kind: reference
    targets: [pins-1]
  - text: "something to keep my hair in place"
    kind: use
    targets: [hairspray-1, pins-1]
  - text: "the mascara or the brush, whichever's closer"
    kind: alternative
    targets: [mascara-1, makeup-brush-1, hairbrush-1]
    why: Either brush could be meant by "the brush".
  - text: "a red lip colour that's not MAC"
    kind: combined
    targets: []
    why: The only red lipstick is MAC; the red Essie is nail polish.
objects:
  - id: lipstick-1
    category: lipstick
    brand: mac
    color: red
    position: [-0.30, 0.15, 0.01]
  - id: lipstick-2
    category: lipstick
    brand: revlon
    color: pink
    position: [-0.25, 0.15, 0.01]
  - id: mascara-1
    category: mascara
    brand: maybelline
    position: [-0.18, 0.18, 0.01]
  - id: makeup-brush-1
    category: makeup brush
    position: [-0.10, 0.20, 0.01]
  - id: hairbrush-1
    category: hairbrush
    position: [0.30, 0.20, 0.02]
  - id: mirror-1
    category: hand mirror
    position: [0.00, 0.10, 0.01]
  - id: micellar-1
    category: bottle
    brand: garnier
    contents: micellar water
    position: [-0.40, 0.40, 0.10]
  - id: pads-1
    category: jar
    contents: cotton pads
    position: [-0.30, 0.42, 0.05]
  - id: perfume-1
    category: perfume bottle
    brand: chanel
    position: [0.10, 0.45, 0.06]
  - id: hairspray-1
    category: can
    brand: elnett
    contents: hairspray
    position: [0.40, 0.45, 0.12]
  - id: pins-1
    category: tin
    contents: bobby pins
    position: [0.20, 0.15, 0.01]
  - id: polish-1
    category: bottle
    brand: essie
    contents: nail polish
    color: red
    position: [0.00, 0.35, 0.03]
