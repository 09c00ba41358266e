name: g4a-dining-table
batch: "grounding-r4a"
description: >
  A dining table after dinner: a bottle of red wine about half full, two wine
  glasses (one with a little wine left in it, the other empty), a jug of water,
  a basket with three bread rolls, a butter dish, a salt shaker, a pepper
  grinder, a bowl of mashed potatoes, a gravy boat and a folded cloth napkin.
requests:
  - text: these potatoes are a bit bland
    kind: need
    targets: [shaker-1, grinder-1, gravy-1, dish-1]
    why: salt, pepper, gravy or butter would all liven up mashed potatoes
  - text: could you pass the salt or the pepper
    kind: alternative
    targets: [shaker-1, grinder-1]
  - text: I'd love some bread
    kind: category
    targets: [roll-1, roll-2, roll-3]
  - text: I'll top myself up from that bottle, actually just give it here
    kind: reference
    targets: [bottle-1]
  - text: something to drink that isn't alcoholic?
    kind: negation
    targets: [jug-1]
  - text: I need an empty glass for some water
    kind: combined
    targets: [glass-2]
  - text: something to wipe my mouth with
    kind: use
    targets: [napkin-1]
  - text: is there anything for dessert?
    kind: category
    targets: []
    why: nothing on the table is a dessert
objects:
  - id: bottle-1
    category: bottle
    contents: red wine
    state: half full
    position: [-0.10, 0.55, 0.15]
  - id: glass-1
    category: wine glass
    contents: red wine
    position: [-0.30, 0.25, 0.10]
  - id: glass-2
    category: wine glass
    state: empty
    position: [0.30, 0.25, 0.10]
  - id: jug-1
    category: jug
    contents: water
    position: [0.05, 0.60, 0.12]
  - id: basket-1
    category: basket
    position: [-0.40, 0.50, 0.04]
  - id: roll-1
    category: bread roll
    in: basket-1
    position: [-0.43, 0.48, 0.06]
  - id: roll-2
    category: bread roll
    in: basket-1
    position: [-0.37, 0.49, 0.06]
  - id: roll-3
    category: bread roll
    in: basket-1
    position: [-0.40, 0.54, 0.06]
  - id: dish-1
    category: butter dish
    contents: butter
    position: [-0.20, 0.45, 0.03]
  - id: shaker-1
    category: salt shaker
    contents: salt
    position: [0.15, 0.45, 0.05]
  - id: grinder-1
    category: pepper grinder
    position: [0.20, 0.46, 0.08]
  - id: bowl-1
    category: bowl
    contents: mashed potatoes
    position: [0.00, 0.35, 0.05]
  - id: gravy-1
    category: gravy boat
    contents: gravy
    position: [0.35, 0.50, 0.05]
  - id: napkin-1
    category: napkin
    material: cloth
    state: folded
    position: [0.45, 0.15, 0.01]
