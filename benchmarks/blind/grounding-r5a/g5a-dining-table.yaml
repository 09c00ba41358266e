name: g5a-dining-table
batch: "grounding-r5a"
description: >
  The dinner table is set with an open bottle of Merlot, two wine glasses (one
  poured with red wine, the other empty), a glass pitcher of water, a salt
  shaker, a pepper grinder, a wicker bread basket holding two bread rolls, a
  butter dish with butter, a dinner knife, a fork, a white cloth napkin, and a
  lit candle.
requests:
  - text: "Could I have some bread?"
    kind: category
    targets: [roll-1, roll-2]
  - text: "I think I've got gravy on my chin."
    kind: need
    targets: [napkin-1]
  - text: "Pass me a glass that hasn't got wine in it."
    kind: negation
    targets: [glass-2]
  - text: "Anything alcoholic left on the table?"
    kind: property
    targets: [bottle-1, glass-1]
  - text: "Pass back the one I've been drinking from, it's still got some in it."
    kind: reference
    targets: [glass-1]
    why: Only the poured wine glass has something in it and is being drunk from.
  - text: "Something to spread the butter with."
    kind: use
    targets: [knife-1]
  - text: "Is there a drink here without any alcohol?"
    kind: combined
    targets: [pitcher-1]
  - text: "Hand me a spoon for the soup."
    kind: category
    targets: []
    why: There is a knife and a fork but no spoon.
objects:
  - id: bottle-1
    category: bottle
    contents: red wine
    kind: merlot
    state: open
    position: [0.00, 0.55, 0.15]
  - id: glass-1
    category: wine glass
    contents: red wine
    position: [0.25, 0.30, 0.10]
  - id: glass-2
    category: wine glass
    state: empty
    position: [-0.25, 0.30, 0.10]
  - id: pitcher-1
    category: pitcher
    contents: water
    material: glass
    position: [-0.15, 0.60, 0.12]
  - id: shaker-1
    category: salt shaker
    contents: salt
    position: [0.10, 0.45, 0.04]
  - id: grinder-1
    category: pepper grinder
    contents: pepper
    position: [0.15, 0.47, 0.08]
  - id: basket-1
    category: bread basket
    material: wicker
    position: [-0.35, 0.50, 0.05]
  - id: roll-1
    category: bread roll
    in: basket-1
    position: [-0.37, 0.50, 0.06]
  - id: roll-2
    category: bread roll
    in: basket-1
    position: [-0.33, 0.51, 0.06]
  - id: dish-1
    category: butter dish
    contents: butter
    position: [0.35, 0.50, 0.03]
  - id: knife-1
    category: knife
    kind: dinner knife
    position: [0.12, 0.15, 0.01]
  - id: fork-1
    category: fork
    position: [-0.12, 0.15, 0.01]
  - id: napkin-1
    category: napkin
    color: white
    material: cloth
    position: [0.00, 0.12, 0.01]
  - id: candle-1
    category: candle
    state: lit
    position: [0.05, 0.65, 0.10]
