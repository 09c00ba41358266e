name: g5b-dorm-desk
batch: "grounding-r5b"
description: >
  A cluttered dorm room desk with a MacBook, AirPods in their case, a
  half-empty can of Monster, a Starbucks cup of cold brew, an unopened cup of
  instant ramen, a box of Kraft mac and cheese, a yellow highlighter, a pink
  highlighter, a textbook, a stack of index cards, a bottle of Tylenol, and a
  phone charger.
requests:
  - text: "Got any food?"
    kind: category
    targets: [cup-2, box-1]
    why: "The ramen and the mac and cheese are food, even though both still need cooking."
  - text: "Where'd my AirPods go?"
    kind: brand
    targets: [earbuds-1]
  - text: "What's here that'll give me a buzz?"
    kind: property
    targets: [can-1, cup-1]
    why: "The Monster and the cold brew have caffeine; there is no alcohol."
  - text: "Dude, my phone's at two percent."
    kind: need
    targets: [charger-1]
  - text: "A highlighter, not the yellow."
    kind: negation
    targets: [highlighter-2]
  - text: "I only drank half of that, pass it back."
    kind: reference
    targets: [can-1]
  - text: "Is there something I could boil water for the ramen in?"
    kind: use
    targets: []
    why: "Nothing on the desk heats or holds water for boiling."
  - text: "A caffeinated drink that didn't come in a can."
    kind: combined
    targets: [cup-1]
objects:
  - id: laptop-1
    category: laptop
    brand: macbook
    position: [0.00, 0.40, 0.01]
  - id: case-1
    category: earbud case
    position: [0.30, 0.20, 0.015]
  - id: earbuds-1
    category: earbuds
    brand: airpods
    position: [0.30, 0.20, 0.015]
    in: case-1
  - id: can-1
    category: can
    contents: energy drink
    brand: monster
    state: half-empty
    position: [0.45, 0.50, 0.08]
  - id: cup-1
    category: cup
    contents: cold brew coffee
    brand: starbucks
    position: [0.40, 0.30, 0.08]
  - id: cup-2
    category: cup
    contents: instant ramen
    state: unopened
    position: [-0.40, 0.55, 0.05]
  - id: box-1
    category: box
    contents: mac and cheese
    brand: kraft
    position: [-0.30, 0.60, 0.05]
  - id: highlighter-1
    category: highlighter
    color: yellow
    position: [-0.15, 0.15, 0.008]
  - id: highlighter-2
    category: highlighter
    color: pink
    position: [-0.10, 0.17, 0.008]
  - id: textbook-1
    category: textbook
    position: [-0.30, 0.25, 0.03]
  - id: cards-1
    category: index cards
    position: [0.15, 0.15, 0.01]
  - id: bottle-1
    category: pill bottle
    brand: tylenol
    contents: acetaminophen
    position: [0.20, 0.60, 0.05]
  - id: charger-1
    category: charger
    kind: phone
    position: [0.05, 0.65, 0.01]
