name: g7a-dining-table
batch: "grounding-r7a"
description: >
  A dining table set for dinner. There is an open bottle of red wine, a wine
  glass with red wine in it, a tumbler of water, a water pitcher, a salt
  shaker, a pepper grinder, a bowl of green salad, a basket of bread rolls, a
  cloth napkin, a fork, a butter knife, a lit candle and a bottle of Tabasco.
requests:
  - kind: property
    text: is there anything spicy on the table?
    targets: [bottle-2, pepper-1]
    why: Tabasco is hot sauce; ground pepper is mildly spicy too.
  - kind: brand
    text: could you pass the Tabasco, please?
    targets: [bottle-2]
  - kind: alternative
    text: salt or pepper, I'm not picky
    targets: [salt-1, pepper-1]
  - kind: need
    text: ugh, I've got sauce all over my fingers
    targets: [napkin-1]
  - kind: negation
    text: I'm driving, so something to drink that isn't alcoholic
    targets: [glass-2, pitcher-1]
  - kind: reference
    text: that's my glass, the one I was having wine from
    targets: [glass-1]
  - kind: use
    text: what can I spread butter on my roll with?
    targets: [knife-1]
  - kind: category
    text: could I get some bread?
    targets: [basket-1]
objects:
  - id: bottle-1
    category: bottle
    contents: red wine
    state: open
    position: [-0.10, 0.55, 0.15]
  - id: glass-1
    category: wine glass
    contents: red wine
    position: [0.25, 0.30, 0.09]
  - id: glass-2
    category: tumbler
    contents: water
    position: [0.35, 0.28, 0.06]
  - id: pitcher-1
    category: pitcher
    contents: water
    position: [0.05, 0.65, 0.12]
  - id: salt-1
    category: salt shaker
    position: [-0.25, 0.45, 0.04]
  - id: pepper-1
    category: pepper grinder
    position: [-0.20, 0.45, 0.07]
  - id: bowl-1
    category: bowl
    contents: green salad
    position: [-0.40, 0.40, 0.05]
  - id: basket-1
    category: basket
    contents: bread rolls
    position: [0.45, 0.55, 0.06]
  - id: napkin-1
    category: napkin
    material: cloth
    position: [-0.20, 0.15, 0.01]
  - id: fork-1
    category: fork
    position: [-0.12, 0.15, 0.01]
  - id: knife-1
    category: butter knife
    position: [0.12, 0.15, 0.01]
  - id: candle-1
    category: candle
    state: lit
    position: [0.00, 0.45, 0.08]
  - id: bottle-2
    category: hot sauce
    brand: tabasco
    position: [-0.30, 0.55, 0.06]
