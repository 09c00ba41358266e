name: g10b-dining-table
batch: "grounding-r10b"
description: >
  A dining table set for dinner: a bottle of red wine, a wine glass half full
  of red wine that the user has been drinking from, a glass of water, a jug of
  water, a wicker basket with two bread rolls in it, a dish of butter, a salt
  shaker, a pepper grinder, a bottle of Heinz ketchup, a lit candle and a
  folded cloth napkin.
requests:
  - text: "Could you pass me some bread?"
    kind: category
    targets: [roll-1, roll-2]
  - text: "Pass the Heinz, would you?"
    kind: brand
    targets: [bottle-2]
  - text: "I fancy something alcoholic."
    kind: property
    targets: [bottle-1, glass-1]
  - text: "Oh no, I've just dribbled gravy down my shirt."
    kind: need
    targets: [napkin-1]
  - text: "Salt or pepper, either one."
    kind: alternative
    targets: [salt-1, pepper-1]
  - text: "Something to drink that isn't wine, please."
    kind: negation
    targets: [glass-2, jug-1]
  - text: "What can I spread the butter with?"
    kind: use
    targets: []
    why: there is no knife or anything else to spread with on the table.
  - text: "Hand me back my glass, I wasn't finished with it."
    kind: reference
    targets: [glass-1]
    why: the user has been drinking from the wine glass.
objects:
  - id: bottle-1
    category: bottle
    contents: red wine
    position: [-0.20, 0.45, 0.15]
  - id: glass-1
    category: wine glass
    contents: red wine
    state: half full
    position: [0.20, 0.15, 0.09]
  - id: glass-2
    category: glass
    contents: water
    position: [0.30, 0.18, 0.06]
  - id: jug-1
    category: jug
    contents: water
    position: [-0.05, 0.50, 0.12]
  - id: basket-1
    category: basket
    material: wicker
    position: [0.00, 0.30, 0.04]
  - id: roll-1
    category: bread roll
    position: [-0.03, 0.30, 0.05]
    in: basket-1
  - id: roll-2
    category: bread roll
    position: [0.03, 0.30, 0.05]
    in: basket-1
  - id: dish-1
    category: butter dish
    contents: butter
    position: [0.12, 0.35, 0.03]
  - id: salt-1
    category: salt shaker
    position: [-0.30, 0.30, 0.05]
  - id: pepper-1
    category: pepper grinder
    position: [-0.25, 0.32, 0.08]
  - id: bottle-2
    category: bottle
    brand: heinz
    contents: ketchup
    position: [-0.40, 0.40, 0.10]
  - id: candle-1
    category: candle
    state: lit
    position: [0.05, 0.60, 0.10]
  - id: napkin-1
    category: napkin
    material: cloth
    state: folded
    position: [0.40, 0.10, 0.01]
