name: g12a-dining-table
batch: "grounding-r12a"
description: >
  A dining table set for dinner: a plate of lasagna, a bowl of salad, a bottle
  of Barefoot red wine, a wine glass half full of red wine, a glass of water, a
  jug of water, a salt shaker, a pepper grinder, a basket of garlic bread, a
  fork, a knife, a white cloth napkin and a lit candle.
requests:
  - text: "anything alcoholic on the table?"
    kind: property
    targets: [bottle-1, wine-glass-1]
  - text: "hmm, this could do with a bit more seasoning"
    kind: need
    targets: [salt-1, pepper-1]
  - text: "a drink that isn't wine, please"
    kind: negation
    targets: [glass-1, jug-1]
  - text: "that jug, could you top me up from it? just pass it"
    kind: reference
    targets: [jug-1]
  - text: "the salad or the bread, I'm not fussy"
    kind: alternative
    targets: [bowl-1, basket-1]
  - text: "something to eat that isn't the lasagna and that I don't need a fork for"
    kind: combined
    targets: [basket-1]
    why: Garlic bread is finger food; salad needs a fork.
  - text: "I need something to wipe my mouth"
    kind: use
    targets: [napkin-1]
  - text: "pour me a splash of the Barefoot"
    kind: brand
    targets: [bottle-1]
objects:
  - id: plate-1
    category: plate
    contents: lasagna
    position: [0.00, 0.20, 0.02]
  - id: bowl-1
    category: bowl
    contents: salad
    position: [-0.30, 0.45, 0.05]
  - id: bottle-1
    category: bottle
    brand: barefoot
    contents: red wine
    position: [0.30, 0.55, 0.15]
  - id: wine-glass-1
    category: wine glass
    contents: red wine
    state: half full
    position: [0.20, 0.30, 0.09]
  - id: glass-1
    category: glass
    contents: water
    position: [0.28, 0.28, 0.06]
  - id: jug-1
    category: jug
    contents: water
    position: [0.45, 0.50, 0.12]
  - id: salt-1
    category: salt shaker
    position: [-0.10, 0.50, 0.04]
  - id: pepper-1
    category: pepper grinder
    position: [-0.05, 0.52, 0.08]
  - id: basket-1
    category: basket
    contents: garlic bread
    position: [0.05, 0.60, 0.05]
  - id: fork-1
    category: fork
    position: [-0.15, 0.20, 0.005]
  - id: knife-1
    category: knife
    position: [0.15, 0.20, 0.005]
  - id: napkin-1
    category: napkin
    material: cloth
    color: white
    position: [-0.22, 0.18, 0.005]
  - id: candle-1
    category: candle
    state: lit
    position: [0.00, 0.70, 0.10]
