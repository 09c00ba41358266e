name: g14a-vanity
batch: "grounding-r14a"
description: >
  A bedroom vanity with a Maybelline mascara, a red MAC lipstick and a pink
  lipstick, a compact mirror, a makeup brush and a bottle of Garnier micellar
  water. There is a bag of cotton pads, a hair dryer, a round hairbrush, a small
  dish of bobby pins, a bottle of Chanel perfume, an eyelash curler and a pair
  of tweezers.
requests:
  - text: "My Chanel, please."
    kind: brand
    targets: [bottle-2]
  - text: "I really need to take my makeup off."
    kind: need
    targets: [bottle-1, pads-1]
  - text: "A lipstick that isn't the red"
    kind: negation
    targets: [lipstick-2]
  - text: "Something to keep my hair back"
    kind: use
    targets: [pins-1]
  - text: "Hand me a brush."
    kind: category
    targets: [brush-1, brush-2]
  - text: "The mascara or the curler"
    kind: alternative
    targets: [mascara-1, curler-1]
  - text: "Something that smells nice"
    kind: property
    targets: [bottle-2]
  - text: "A brush for my hair, not the makeup one"
    kind: combined
    targets: [brush-2]
objects:
  - id: mascara-1
    category: mascara
    brand: maybelline
    position: [-0.40, 0.20, 0.01]
  - id: lipstick-1
    category: lipstick
    brand: mac
    color: red
    position: [-0.32, 0.18, 0.02]
  - id: lipstick-2
    category: lipstick
    color: pink
    position: [-0.27, 0.18, 0.02]
  - id: mirror-1
    category: mirror
    kind: compact
    position: [-0.15, 0.25, 0.01]
  - id: brush-1
    category: makeup brush
    position: [-0.08, 0.15, 0.01]
  - id: bottle-1
    category: bottle
    brand: garnier
    contents: micellar water
    position: [0.00, 0.45, 0.10]
  - id: pads-1
    category: bag
    contents: cotton pads
    position: [0.08, 0.40, 0.04]
  - id: dryer-1
    category: hair dryer
    position: [0.30, 0.45, 0.08]
  - id: brush-2
    category: hairbrush
    kind: round
    position: [0.20, 0.15, 0.02]
  - id: dish-1
    category: dish
    size: 1
    position: [0.15, 0.30, 0.01]
  - id: pins-1
    category: bobby pin
    position: [0.15, 0.30, 0.02]
    in: dish-1
  - id: bottle-2
    category: perfume
    brand: chanel
    position: [0.40, 0.35, 0.06]
  - id: curler-1
    category: eyelash curler
    position: [0.35, 0.12, 0.01]
  - id: tweezers-1
    category: tweezers
    position: [0.42, 0.15, 0.01]
