name: g8a-vanity-table
batch: "grounding-r8a"
description: >
  A vanity table with a Maybelline mascara, a red lipstick, a nude lipstick, a
  compact of pressed powder, a makeup brush, a bottle of Cetaphil face wash, a
  jar of moisturizer, a pack of makeup remover wipes, a hair straightener that
  is still hot, a bottle of Chanel No. 5 perfume, and a cup full of bobby pins.
requests:
  - text: My Chanel, please.
    kind: brand
    targets: [bottle-2]
  - text: A lipstick that isn't red.
    kind: negation
    targets: [lipstick-2]
  - text: something moisturizing
    kind: property
    targets: [jar-1]
  - text: Ugh, my mascara's smudged everywhere.
    kind: need
    targets: [pack-1, bottle-1]
    why: the remover wipes take it off, and the face wash would too
  - text: I need something to pin my bun in place.
    kind: use
    targets: [cup-1]
  - text: Careful with that one, it's still hot. Pass it by the handle.
    kind: reference
    targets: [straightener-1]
  - text: The powder or the brush, either one.
    kind: alternative
    targets: [compact-1, brush-1]
  - text: Got any nail polish?
    kind: category
    targets: []
    why: there is no nail polish on the table
objects:
  - {id: mascara-1, category: mascara, brand: maybelline, position: [-0.45, 0.20, 0.02]}
  - {id: lipstick-1, category: lipstick, color: red, position: [-0.35, 0.15, 0.02]}
  - {id: lipstick-2, category: lipstick, color: nude, position: [-0.30, 0.18, 0.02]}
  - {id: compact-1, category: compact, contents: pressed powder, position: [-0.18, 0.25, 0.01]}
  - {id: brush-1, category: makeup brush, position: [-0.10, 0.15, 0.01]}
  - {id: bottle-1, category: bottle, brand: cetaphil, contents: face wash, position: [0.05, 0.45, 0.09]}
  - {id: jar-1, category: jar, contents: moisturizer, position: [0.15, 0.40, 0.03]}
  - {id: pack-1, category: makeup remover wipes, position: [0.25, 0.30, 0.02]}
  - {id: straightener-1, category: hair straightener, state: hot, position: [0.40, 0.20, 0.02]}
  - {id: bottle-2, category: bottle, brand: chanel, contents: perfume, kind: no. 5, position: [0.50, 0.50, 0.07]}
  - {id: cup-1, category: cup, contents: bobby pins, position: [0.55, 0.30, 0.04]}
