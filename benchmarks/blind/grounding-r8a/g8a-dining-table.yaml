name: g8a-dining-table
batch: "grounding-r8a"
description: >
  The dining table after dinner: a bottle of red wine about half full, two wine
  glasses (one with a little red wine left in it, one empty), a glass pitcher
  of water, a salt shaker, a pepper grinder, a bowl of mashed potatoes, a plate
  with a slice of chocolate cake just out of the fridge, a fork, a steak knife,
  a cloth napkin, and a lit candle.
requests:
  - text: That glass with a bit of wine still in it, pass it over.
    kind: reference
    targets: [glass-1]
  - text: Something to drink that isn't alcoholic?
    kind: negation
    targets: [pitcher-1]
  - text: anything sweet left on the table?
    kind: property
    targets: [cake-1]
  - text: These potatoes really need seasoning.
    kind: need
    targets: [shaker-1, grinder-1]
  - text: Wine or water, I'm not picky.
    kind: alternative
    targets: [bottle-1, pitcher-1]
    why: the wine left in someone else's glass is a leftover, not a drink to offer
  - text: what do I cut my steak with?
    kind: use
    targets: [knife-1]
  - text: Pass me a utensil, any one.
    kind: category
    targets: [fork-1, knife-1]
  - text: Is there anything warm and sweet for dessert?
    kind: combined
    targets: []
    why: the cake is cold from the fridge and the mashed potatoes are not sweet
objects:
  - {id: bottle-1, category: bottle, contents: red wine, state: half full, position: [-0.40, 0.50, 0.15]}
  - {id: glass-1, category: wine glass, contents: red wine, position: [-0.25, 0.25, 0.08]}
  - {id: glass-2, category: wine glass, state: empty, position: [0.25, 0.28, 0.08]}
  - {id: pitcher-1, category: pitcher, contents: water, material: glass, position: [0.00, 0.60, 0.12]}
  - {id: shaker-1, category: salt shaker, position: [-0.10, 0.45, 0.04]}
  - {id: grinder-1, category: pepper grinder, position: [-0.05, 0.47, 0.08]}
  - {id: bowl-1, category: bowl, contents: mashed potatoes, position: [0.12, 0.48, 0.04]}
  - {id: plate-1, category: plate, position: [0.35, 0.15, 0.01]}
  - {id: cake-1, category: cake, flavor: chocolate, state: cold, in: plate-1, position: [0.35, 0.15, 0.04]}
  - {id: fork-1, category: fork, position: [0.48, 0.14, 0.01]}
  - {id: knife-1, category: steak knife, position: [0.52, 0.15, 0.01]}
  - {id: napkin-1, category: napkin, material: cloth, position: [-0.50, 0.15, 0.01]}
  - {id: candle-1, category: candle, state: lit, position: [0.10, 0.70, 0.10]}
