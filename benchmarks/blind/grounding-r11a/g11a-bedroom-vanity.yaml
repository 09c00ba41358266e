name: g11a-bedroom-vanity
batch: "grounding-r11a"
description: >
  A bedroom vanity: a red MAC lipstick, a nude lipstick with no label, a
  Maybelline mascara, a compact mirror, a makeup brush, a bottle of Chanel
  No. 5 perfume, a jar of cotton pads, a bottle of micellar water, a hair
  tie, a bobby pin, a round hairbrush, and a flat iron that is still hot.
requests:
  - text: "A lipstick, just not the MAC."
    kind: negation
    targets: [lipstick-2]
  - text: "What can I take my makeup off with?"
    kind: use
    targets: [bottle-2, jar-1]
  - text: "My hair keeps falling in my face while I do my eyeliner."
    kind: need
    targets: [hair-tie-1, bobby-pin-1]
  - text: "Don't touch anything that's hot. Which one is it?"
    kind: property
    targets: [flat-iron-1]
  - text: "Could you spritz me with the Chanel?"
    kind: brand
    targets: [bottle-1]
  - text: "That little round one that snaps open, I want to check my teeth."
    kind: reference
    targets: [mirror-1]
  - text: "The red lipstick or the mascara, either."
    kind: alternative
    targets: [lipstick-1, mascara-1]
  - text: "A brush, not the one for hair."
    kind: combined
    targets: [brush-1]
objects:
  - id: lipstick-1
    category: lipstick
    brand: "mac"
    color: "red"
    position: [-0.40, 0.20, 0.02]
  - id: lipstick-2
    category: lipstick
    color: "nude"
    position: [-0.33, 0.20, 0.02]
  - id: mascara-1
    category: mascara
    brand: "maybelline"
    position: [-0.25, 0.22, 0.02]
  - id: mirror-1
    category: compact mirror
    position: [-0.12, 0.15, 0.01]
  - id: brush-1
    category: makeup brush
    position: [0.00, 0.18, 0.01]
  - id: bottle-1
    category: bottle
    brand: "chanel"
    product: "no. 5"
    contents: "perfume"
    position: [0.10, 0.40, 0.07]
  - id: jar-1
    category: jar
    contents: "cotton pads"
    position: [0.20, 0.35, 0.06]
  - id: bottle-2
    category: bottle
    contents: "micellar water"
    position: [0.30, 0.40, 0.09]
  - id: hair-tie-1
    category: hair tie
    position: [0.25, 0.15, 0.00]
  - id: bobby-pin-1
    category: bobby pin
    position: [0.32, 0.15, 0.00]
  - id: hairbrush-1
    category: hairbrush
    kind: "round"
    position: [0.42, 0.22, 0.02]
  - id: flat-iron-1
    category: flat iron
    state: "hot"
    position: [0.50, 0.45, 0.02]
