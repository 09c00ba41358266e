name: g4a-vanity-table
batch: "grounding-r4a"
description: >
  A vanity table with a red MAC lipstick, a tube of Maybelline mascara, a
  compact mirror, a hairbrush, a bottle of Chanel No. 5, a jar of Nivea cream,
  a pack of makeup remover wipes, a bottle of nail polish remover, a bottle of
  pink nail polish, a hair tie and a little dish with two bobby pins in it.
requests:
  - text: I need to get this makeup off before bed
    kind: use
    targets: [pack-1]
  - text: my hair keeps falling in my face while I do my eyeliner
    kind: need
    targets: [tie-1, pin-1, pin-2]
  - text: my Chanel, please
    kind: brand
    targets: [bottle-1]
  - text: a nail polish that isn't pink
    kind: negation
    targets: []
    why: the only nail polish is pink
  - text: something that smells lovely
    kind: property
    targets: [bottle-1]
  - text: the mirror or the brush, whichever you can reach
    kind: alternative
    targets: [mirror-1, hairbrush-1]
  - text: pass me that lipstick
    kind: reference
    targets: [lipstick-1]
  - text: hand me some makeup
    kind: category
    targets: [lipstick-1, mascara-1]
    why: lipstick and mascara are makeup; nail polish, cream and perfume are usually not called makeup
objects:
  - id: lipstick-1
    category: lipstick
    brand: mac
    color: red
    position: [-0.30, 0.15, 0.02]
  - id: mascara-1
    category: mascara
    brand: maybelline
    position: [-0.22, 0.15, 0.02]
  - id: mirror-1
    category: compact mirror
    position: [-0.10, 0.10, 0.01]
  - id: hairbrush-1
    category: hairbrush
    position: [0.05, 0.25, 0.02]
  - id: bottle-1
    category: bottle
    brand: chanel
    contents: perfume
    position: [0.20, 0.40, 0.07]
  - id: jar-1
    category: jar
    brand: nivea
    contents: cream
    position: [0.30, 0.35, 0.03]
  - id: pack-1
    category: pack
    contents: makeup remover wipes
    position: [-0.40, 0.35, 0.02]
  - id: bottle-2
    category: bottle
    contents: nail polish remover
    position: [0.40, 0.30, 0.06]
  - id: bottle-3
    category: bottle
    contents: nail polish
    color: pink
    position: [0.35, 0.15, 0.03]
  - id: tie-1
    category: hair tie
    position: [0.15, 0.10, 0.01]
  - id: dish-1
    category: dish
    position: [0.00, 0.40, 0.01]
  - id: pin-1
    category: bobby pin
    in: dish-1
    position: [-0.01, 0.40, 0.02]
  - id: pin-2
    category: bobby pin
    in: dish-1
    position: [0.01, 0.40, 0.02]
