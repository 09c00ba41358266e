name: g13b-dining-table
batch: "grounding-r13b"
description: >
  A dining table is set for dinner. There is a bottle of Barefoot red wine,
  one wine glass already poured with red wine and one empty wine glass, a
  pitcher of water, a basket with two bread rolls, a stick of butter on a
  butter dish, a bowl of salad, a salt shaker, a pepper grinder, a fork, and
  a steak knife.
requests:
  - text: "Could you pass the bread?"
    kind: category
    targets: [roll-1, roll-2]
  - text: "Is there anything alcoholic?"
    kind: property
    targets: [bottle-1, glass-1]
  - text: "This is so bland, it needs some seasoning."
    kind: need
    targets: [shaker-1, grinder-1]
  - text: "That glass with the wine in it is mine, pass it over."
    kind: reference
    targets: [glass-1]
  - text: "I need something to get through this steak."
    kind: use
    targets: [knife-1]
  - text: "I'd like a drink that isn't wine."
    kind: negation
    targets: [pitcher-1]
  - text: "A piece of silverware that isn't a knife."
    kind: combined
    targets: [fork-1]
  - text: "Butter or olive oil for my roll?"
    kind: alternative
    targets: [butter-1]
objects:
  - id: bottle-1
    category: bottle
    brand: barefoot
    contents: red wine
    position: [-0.40, 0.50, 0.15]
  - id: glass-1
    category: wine glass
    contents: red wine
    position: [-0.25, 0.30, 0.09]
  - id: glass-2
    category: wine glass
    state: empty
    position: [0.25, 0.30, 0.09]
  - id: pitcher-1
    category: pitcher
    contents: water
    position: [0.00, 0.60, 0.12]
  - id: basket-1
    category: basket
    position: [-0.10, 0.45, 0.05]
  - id: roll-1
    category: bread roll
    position: [-0.12, 0.45, 0.06]
    in: basket-1
  - id: roll-2
    category: bread roll
    position: [-0.08, 0.46, 0.06]
    in: basket-1
  - id: dish-1
    category: butter dish
    position: [0.15, 0.50, 0.01]
  - id: butter-1
    category: butter
    position: [0.15, 0.50, 0.03]
    rests_on: dish-1
  - id: bowl-1
    category: bowl
    contents: salad
    position: [0.35, 0.55, 0.05]
  - id: shaker-1
    category: salt shaker
    position: [0.05, 0.70, 0.05]
  - id: grinder-1
    category: pepper grinder
    position: [0.10, 0.70, 0.08]
  - id: fork-1
    category: fork
    position: [-0.15, 0.10, 0.01]
  - id: knife-1
    category: knife
    kind: steak knife
    position: [0.15, 0.10, 0.01]
