name: g9b-dining-table
batch: "grounding-r9b"
description: >
  A dining table set for dinner. There is a bottle of red wine, a glass of red
  wine already poured, an empty wine glass, and a pitcher of iced water. A
  basket holds two bread rolls. A salt shaker and a pepper grinder stand in the
  middle next to a bottle of Tabasco. There is a plate of roast chicken, a bowl
  of mashed potatoes, and a steak knife. A stack of paper napkins is at
  the right.
requests:
  - text: the one I just poured, can you hand it to me
    kind: reference
    targets: [glass-1]
  - text: could you pass the salt or the pepper, either's fine
    kind: alternative
    targets: [shaker-1, grinder-1]
  - text: I want something to give this chicken a bit of a kick
    kind: property
    targets: [bottle-2, grinder-1]
    why: hot sauce and pepper are both spicy
  - text: I'm driving tonight, so something to drink without alcohol
    kind: combined
    targets: [pitcher-1]
  - text: is there any Tabasco
    kind: brand
    targets: [bottle-2]
  - text: oops, spilled gravy all down my chin
    kind: need
    targets: [napkins-1]
  - text: some bread please
    kind: category
    targets: [roll-1, roll-2]
objects:
  - {id: bottle-1, category: bottle, contents: red wine, position: [-0.40, 0.40, 0.15]}
  - {id: glass-1, category: wine glass, contents: red wine, state: full, position: [-0.30, 0.20, 0.08]}
  - {id: glass-2, category: wine glass, state: empty, position: [-0.20, 0.22, 0.08]}
  - {id: pitcher-1, category: pitcher, contents: iced water, state: cold, position: [-0.05, 0.45, 0.12]}
  - {id: basket-1, category: basket, position: [0.10, 0.40, 0.05]}
  - {id: roll-1, category: bread roll, in: basket-1, position: [0.08, 0.40, 0.06]}
  - {id: roll-2, category: bread roll, in: basket-1, position: [0.12, 0.41, 0.06]}
  - {id: shaker-1, category: salt shaker, position: [0.00, 0.30, 0.04]}
  - {id: grinder-1, category: pepper grinder, position: [0.04, 0.30, 0.07]}
  - {id: bottle-2, category: hot sauce, brand: tabasco, position: [0.08, 0.30, 0.05]}
  - {id: plate-1, category: plate, contents: roast chicken, position: [0.00, 0.12, 0.02]}
  - {id: bowl-1, category: bowl, contents: mashed potatoes, position: [0.20, 0.20, 0.04]}
  - {id: knife-1, category: steak knife, position: [0.12, 0.10, 0.01]}
  - {id: napkins-1, category: napkins, material: paper, position: [0.40, 0.15, 0.02]}
