name: g14a-dining-table
batch: "grounding-r14a"
description: >
  The dining table is set for dinner. There is a bottle of Merlot, a wine glass
  with red wine in it and an empty wine glass, and a glass pitcher of water.
  There is a salt shaker, a pepper grinder and a bottle of Heinz ketchup, a
  bowl of hot mashed potatoes, a basket of bread rolls and a plate of roast
  chicken. A stack of napkins, a fork and a steak knife lie by the near edge.
requests:
  - text: "Is there anything to drink that isn't alcoholic?"
    kind: negation
    targets: [pitcher-1]
  - text: "Hm, this is a bit bland."
    kind: need
    targets: [shaker-1, grinder-1, bottle-2]
    why: salt, pepper or ketchup would all add flavour
  - text: "Pass the Heinz, please."
    kind: brand
    targets: [bottle-2]
  - text: "I need something to cut this chicken."
    kind: use
    targets: [knife-1]
  - text: "Could you pass either the rolls or the potatoes?"
    kind: alternative
    targets: [basket-1, bowl-1]
  - text: "The glass that's already been poured is mine."
    kind: reference
    targets: [glass-1]
  - text: "What are we having for dessert? Pass it down."
    kind: category
    targets: []
    why: nothing on the table is a dessert
  - text: "Anything hot on the table?"
    kind: property
    targets: [bowl-1]
    why: only the mashed potatoes are described as hot
objects:
  - id: bottle-1
    category: bottle
    contents: red wine
    kind: merlot
    position: [-0.30, 0.55, 0.15]
  - id: glass-1
    category: wine glass
    contents: red wine
    position: [-0.20, 0.30, 0.10]
  - id: glass-2
    category: wine glass
    state: empty
    position: [0.20, 0.30, 0.10]
  - id: pitcher-1
    category: pitcher
    contents: water
    material: glass
    position: [0.00, 0.60, 0.12]
  - id: shaker-1
    category: salt shaker
    position: [-0.08, 0.45, 0.04]
  - id: grinder-1
    category: pepper grinder
    position: [-0.03, 0.45, 0.08]
  - id: bottle-2
    category: bottle
    brand: heinz
    contents: ketchup
    position: [0.08, 0.48, 0.10]
  - id: bowl-1
    category: bowl
    contents: mashed potatoes
    state: hot
    position: [0.30, 0.55, 0.05]
  - id: basket-1
    category: basket
    contents: bread rolls
    position: [-0.40, 0.40, 0.05]
  - id: plate-1
    category: plate
    contents: roast chicken
    position: [0.00, 0.30, 0.03]
  - id: napkins-1
    category: napkin
    position: [-0.35, 0.08, 0.01]
  - id: fork-1
    category: fork
    position: [-0.12, 0.10, 0.01]
  - id: knife-1
    category: knife
    kind: steak
    position: [0.12, 0.10, 0.01]
