name: g13b-vanity
batch: "grounding-r13b"
description: >
  A vanity table holds a tube of Maybelline mascara, a red MAC lipstick, a pink
  lipstick, a powder compact, a makeup sponge, a bottle of Garnier micellar
  water, a jar of cotton pads, a pair of tweezers, a hair tie, a bottle of
  Chanel No. 5 perfume, and a curling iron that is still hot from being used a
  minute ago.
requests:
  - text: "A lipstick, but not the red one."
    kind: negation
    targets: [lipstick-2]
  - text: "Ugh, my eyebrows are a mess."
    kind: need
    targets: [tweezers-1]
  - text: "Something that smells nice."
    kind: property
    targets: [bottle-2]
  - text: "I want to take my makeup off before bed."
    kind: use
    targets: [bottle-1, jar-1]
    why: "Micellar water and cotton pads are both used to remove makeup."
  - text: "The Chanel, please."
    kind: brand
    targets: [bottle-2]
  - text: "I need the thing I was curling my hair with a minute ago."
    kind: reference
    targets: [iron-1]
  - text: "Eyeliner or mascara, whichever's there."
    kind: alternative
    targets: [mascara-1]
  - text: "A red lipstick that isn't MAC."
    kind: combined
    targets: []
    why: "The only red lipstick is the MAC one."
objects:
  - id: mascara-1
    category: mascara
    brand: maybelline
    position: [-0.40, 0.20, 0.01]
  - id: lipstick-1
    category: lipstick
    brand: mac
    color: red
    position: [-0.30, 0.15, 0.01]
  - id: lipstick-2
    category: lipstick
    color: pink
    position: [-0.24, 0.15, 0.01]
  - id: compact-1
    category: compact
    contents: powder
    position: [-0.12, 0.25, 0.01]
  - id: sponge-1
    category: makeup sponge
    position: [-0.02, 0.12, 0.02]
  - id: bottle-1
    category: bottle
    brand: garnier
    contents: micellar water
    position: [0.08, 0.35, 0.10]
  - id: jar-1
    category: jar
    contents: cotton pads
    position: [0.18, 0.33, 0.05]
  - id: tweezers-1
    category: tweezers
    position: [0.15, 0.10, 0.01]
  - id: tie-1
    category: hair tie
    position: [0.25, 0.08, 0.005]
  - id: bottle-2
    category: perfume
    brand: chanel
    product: "no. 5"
    position: [0.30, 0.40, 0.07]
  - id: iron-1
    category: curling iron
    state: hot
    position: [0.45, 0.25, 0.02]
