name: g5b-makeup-vanity
batch: "grounding-r5b"
description: >
  A vanity table with a red MAC lipstick, a nude lipstick, a Maybelline
  mascara, a compact of pressed powder, a round makeup brush, a Beautyblender
  sponge, a bottle of micellar water, a pack of cotton pads, a pair of
  tweezers, a hair straightener, a bottle of Chanel No. 5 perfume, and a
  hand mirror.
requests:
  - text: "Give me a lipstick."
    kind: category
    targets: [lipstick-1, lipstick-2]
  - text: "Something that smells nice."
    kind: property
    targets: [bottle-2]
  - text: "I have to get all this makeup off before bed."
    kind: need
    targets: [bottle-1, pads-1]
    why: "Micellar water and cotton pads are both for removing makeup."
  - text: "Lipstick, but not the red."
    kind: negation
    targets: [lipstick-2]
  - text: "Something to pluck my eyebrows with."
    kind: use
    targets: [tweezers-1]
  - text: "The MAC one, the red."
    kind: combined
    targets: [lipstick-1]
  - text: "The brush or the sponge, for my foundation."
    kind: alternative
    targets: [brush-1, sponge-1]
  - text: "Anything I could paint my nails with?"
    kind: use
    targets: []
    why: "There is no nail polish on the vanity."
objects:
  - id: lipstick-1
    category: lipstick
    brand: mac
    color: red
    position: [-0.20, 0.15, 0.02]
  - id: lipstick-2
    category: lipstick
    color: nude
    position: [-0.15, 0.17, 0.02]
  - id: mascara-1
    category: mascara
    brand: maybelline
    position: [-0.05, 0.15, 0.02]
  - id: compact-1
    category: compact
    contents: pressed powder
    position: [0.05, 0.20, 0.01]
  - id: brush-1
    category: makeup brush
    shape: round
    position: [0.15, 0.15, 0.01]
  - id: sponge-1
    category: makeup sponge
    brand: beautyblender
    position: [0.25, 0.18, 0.03]
  - id: bottle-1
    category: bottle
    contents: micellar water
    position: [0.35, 0.45, 0.10]
  - id: pads-1
    category: pack
    contents: cotton pads
    position: [0.25, 0.45, 0.04]
  - id: tweezers-1
    category: tweezers
    position: [-0.30, 0.25, 0.005]
  - id: straightener-1
    category: hair straightener
    position: [-0.40, 0.50, 0.02]
  - id: bottle-2
    category: bottle
    contents: perfume
    brand: chanel
    position: [0.00, 0.50, 0.06]
  - id: mirror-1
    category: mirror
    kind: hand
    position: [0.10, 0.35, 0.01]
