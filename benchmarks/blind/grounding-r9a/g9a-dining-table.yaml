name: g9a-dining-table
batch: "grounding-r9a"
description: >
  The dining table is set with a bottle of red wine, a glass of red wine, an
  empty wine glass, a jug of water, a bottle of Heinz ketchup, a salt shaker,
  a pepper grinder, a bowl of mashed potatoes, a plate of roast chicken, a
  basket of bread rolls, and a candle in a brass holder.
requests:
  - text: a condiment
    kind: category
    targets: [ketchup-1, salt-1, pepper-1]
  - text: pass the Heinz
    kind: brand
    targets: [ketchup-1]
  - text: this needs more seasoning
    kind: need
    targets: [salt-1, pepper-1, ketchup-1]
  - text: pour some of that into the empty one
    kind: reference
    targets: [bottle-1]
    why: '"that" is most naturally the wine bottle, "the empty one" the empty glass'
  - text: something to drink that isn't alcoholic
    kind: negation
    targets: [jug-1]
  - text: either a roll or some potatoes
    kind: alternative
    targets: [roll-1, roll-2, bowl-1]
  - text: the glass that's already got wine in it
    kind: combined
    targets: [glass-1]
objects:
  - {id: bottle-1, category: bottle, contents: red wine, position: [-0.40, 0.50, 0.15]}
  - {id: glass-1, category: wine glass, contents: red wine, position: [-0.30, 0.30, 0.08]}
  - {id: glass-2, category: wine glass, state: empty, position: [0.30, 0.30, 0.08]}
  - {id: jug-1, category: jug, contents: water, position: [0.00, 0.60, 0.12]}
  - {id: ketchup-1, category: ketchup, brand: heinz, position: [0.15, 0.55, 0.10]}
  - {id: salt-1, category: salt shaker, position: [0.20, 0.45, 0.04]}
  - {id: pepper-1, category: pepper grinder, position: [0.25, 0.45, 0.08]}
  - {id: bowl-1, category: bowl, contents: mashed potatoes, position: [-0.15, 0.45, 0.05]}
  - {id: plate-1, category: plate, contents: roast chicken, position: [0.00, 0.40, 0.04]}
  - {id: basket-1, category: basket, contents: bread rolls, position: [-0.30, 0.60, 0.06]}
  - {id: roll-1, category: bread roll, in: basket-1, position: [-0.32, 0.60, 0.07]}
  - {id: roll-2, category: bread roll, in: basket-1, position: [-0.28, 0.61, 0.07]}
  - {id: candle-1, category: candle, rests_on: holder-1, position: [0.40, 0.65, 0.15]}
  - {id: holder-1, category: candle holder, material: brass, position: [0.40, 0.65, 0.05]}
