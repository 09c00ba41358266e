name: g8b-vanity-table
batch: "grounding-r8b"
description: >
  A vanity table with a red MAC lipstick and a nude Maybelline lipstick, a
  Maybelline mascara, a powder compact, a makeup brush, a bottle of Chanel
  perfume, a bottle of pink nail polish the user has just painted her nails
  with, a bottle of nail polish remover, a jar of cotton pads, a hand mirror,
  a pair of tweezers and a hairbrush.
requests:
  - text: "Can you hand me the Maybelline?"
    kind: brand
    targets: [lipstick-2, mascara-1]
    why: Both the nude lipstick and the mascara are Maybelline.
  - text: "A lipstick that isn't red."
    kind: negation
    targets: [lipstick-2]
  - text: "My polish is all chipped, I want to take it off completely."
    kind: need
    targets: [bottle-3, jar-1]
    why: Remover does the job, with cotton pads to apply it.
  - text: "Something that smells nice."
    kind: property
    targets: [bottle-1]
  - text: "Either the hand mirror or the compact, I just need to check my face."
    kind: alternative
    targets: [mirror-1, compact-1]
  - text: "A Maybelline that isn't a lipstick."
    kind: combined
    targets: [mascara-1]
  - text: "The polish I just did my nails with, it needs its cap on."
    kind: reference
    targets: [bottle-2]
  - text: "Any eyeliner on there?"
    kind: category
    targets: []
    why: There is mascara but no eyeliner.
objects:
  - id: lipstick-1
    category: lipstick
    brand: mac
    color: red
    position: [-0.40, 0.15, 0.03]
  - id: lipstick-2
    category: lipstick
    brand: maybelline
    color: nude
    position: [-0.33, 0.15, 0.03]
  - id: mascara-1
    category: mascara
    brand: maybelline
    position: [-0.25, 0.18, 0.02]
  - id: compact-1
    category: compact
    contents: powder
    position: [-0.10, 0.12, 0.01]
  - id: brush-1
    category: makeup brush
    position: [0.00, 0.10, 0.01]
  - id: bottle-1
    category: bottle
    brand: chanel
    contents: perfume
    position: [0.10, 0.45, 0.07]
  - id: bottle-2
    category: bottle
    contents: nail polish
    color: pink
    position: [0.20, 0.20, 0.03]
  - id: bottle-3
    category: bottle
    contents: nail polish remover
    position: [0.30, 0.40, 0.08]
  - id: jar-1
    category: jar
    contents: cotton pads
    position: [0.38, 0.35, 0.05]
  - id: mirror-1
    category: hand mirror
    position: [-0.15, 0.40, 0.01]
  - id: tweezers-1
    category: tweezers
    position: [0.45, 0.12, 0.005]
  - id: hairbrush-1
    category: hairbrush
    position: [0.50, 0.30, 0.02]
