name: g8b-dining-table
batch: "grounding-r8b"
description: >
  A set dining table with a plate of spaghetti, a bowl of salad, a wine glass
  of red wine that the user has just refilled from a bottle of Yellow Tail red
  wine, a glass of water, a salt shaker and a pepper shaker, a fork, a table
  knife, a red cloth napkin, a bread basket with two rolls in it, and a lit
  candle.
requests:
  - text: "Could you pass the bread down this end?"
    kind: category
    targets: [roll-1, roll-2]
  - text: "Slide me the bottle I just poured from."
    kind: reference
    targets: [bottle-1]
  - text: "Which of these has alcohol in it? Give me one."
    kind: property
    targets: [glass-1, bottle-1]
  - text: "Something to drink that isn't wine."
    kind: negation
    targets: [glass-2]
  - text: "I've got sauce all over my fingers."
    kind: need
    targets: [napkin-1]
  - text: "What can I twirl this spaghetti with?"
    kind: use
    targets: [fork-1]
  - text: "Salt or pepper, whichever's nearer."
    kind: alternative
    targets: [shaker-1, shaker-2]
  - text: "Is there any dessert?"
    kind: category
    targets: []
    why: Nothing on the table is a dessert.
objects:
  - id: plate-1
    category: plate
    contents: spaghetti
    position: [0.00, 0.15, 0.02]
  - id: bowl-1
    category: bowl
    contents: salad
    position: [0.25, 0.35, 0.05]
  - id: glass-1
    category: wine glass
    contents: red wine
    position: [0.22, 0.10, 0.09]
  - id: bottle-1
    category: bottle
    brand: yellow tail
    contents: red wine
    position: [0.35, 0.45, 0.15]
  - id: glass-2
    category: glass
    contents: water
    position: [0.30, 0.12, 0.06]
  - id: shaker-1
    category: salt shaker
    position: [-0.05, 0.45, 0.04]
  - id: shaker-2
    category: pepper shaker
    position: [0.02, 0.45, 0.04]
  - id: fork-1
    category: fork
    position: [-0.18, 0.15, 0.01]
  - id: knife-1
    category: knife
    kind: table knife
    position: [0.18, 0.15, 0.01]
  - id: napkin-1
    category: napkin
    material: cloth
    color: red
    position: [-0.25, 0.12, 0.01]
  - id: basket-1
    category: bread basket
    position: [-0.30, 0.45, 0.04]
  - id: roll-1
    category: roll
    position: [-0.32, 0.45, 0.06]
    in: basket-1
  - id: roll-2
    category: roll
    position: [-0.28, 0.46, 0.06]
    in: basket-1
  - id: candle-1
    category: candle
    state: lit
    position: [0.10, 0.55, 0.10]
