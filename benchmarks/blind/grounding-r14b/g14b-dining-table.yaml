name: g14b-dining-table
batch: "grounding-r14b"
description: >
  A dining table set for dinner: a bottle of red wine, two wine glasses, one
  with wine in it and one empty, a jug of water, a basket of bread rolls, a salt
  shaker, a pepper grinder, a bowl of salad, a fork, a steak knife, a cloth
  napkin, and a lit candle.
requests:
  - text: "Hand me the glass I just poured."
    kind: reference
    targets: [glass-1]
    why: "The poured glass is the one with wine in it."
  - text: "This is a bit bland, honestly."
    kind: need
    targets: [salt-shaker-1, pepper-grinder-1]
  - text: "Bread or salad, I don't mind which."
    kind: alternative
    targets: [basket-1, bowl-1]
  - text: "Pass me anything with alcohol in it."
    kind: property
    targets: [bottle-1, glass-1]
  - text: "What can I cut this steak with?"
    kind: use
    targets: [knife-1]
  - text: "I'd like a drink that isn't wine."
    kind: negation
    targets: [jug-1]
  - text: "Something to wipe my mouth on that isn't paper."
    kind: combined
    targets: [napkin-1]
  - text: "Is there a spoon for the soup?"
    kind: category
    targets: []
    why: "The only cutlery is a fork and a steak knife."
objects:
  - id: bottle-1
    category: bottle
    contents: red wine
    position: [-0.30, 0.50, 0.15]
  - id: glass-1
    category: wine glass
    contents: red wine
    position: [-0.15, 0.35, 0.09]
  - id: glass-2
    category: wine glass
    state: empty
    position: [0.15, 0.35, 0.09]
  - id: jug-1
    category: jug
    contents: water
    position: [0.00, 0.55, 0.12]
  - id: basket-1
    category: basket
    contents: bread rolls
    position: [0.35, 0.55, 0.05]
  - id: salt-shaker-1
    category: salt shaker
    position: [-0.05, 0.45, 0.04]
  - id: pepper-grinder-1
    category: pepper grinder
    position: [0.05, 0.45, 0.08]
  - id: bowl-1
    category: bowl
    contents: salad
    position: [-0.40, 0.30, 0.05]
  - id: fork-1
    category: fork
    position: [-0.12, 0.15, 0.01]
  - id: knife-1
    category: knife
    kind: steak knife
    position: [0.12, 0.15, 0.01]
  - id: napkin-1
    category: napkin
    material: cloth
    position: [-0.22, 0.15, 0.01]
  - id: candle-1
    category: candle
    state: lit
    position: [0.25, 0.65, 0.08]
