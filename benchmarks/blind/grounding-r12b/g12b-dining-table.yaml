name: g12b-dining-table
batch: "grounding-r12b"
description: >
  A dinner table set for two. There is a bottle of red wine and two wine glasses,
  one empty and one still half full of red wine. Around the middle are a pitcher
  of water, a salt shaker, a pepper grinder, a bottle of Heinz ketchup, a bottle
  of Tabasco sauce, a bowl of mashed potatoes, a plate of roast chicken, a basket
  of bread rolls and a stack of paper napkins.
requests:
  - text: I like my food with some heat, what've we got?
    kind: property
    targets: [bottle-3, grinder-1]
    why: Tabasco is the spicy one; black pepper counts for a bit of heat
  - text: oh no, I just dribbled gravy down my shirt
    kind: need
    targets: [napkin-1]
  - text: can you pass my glass? the one I've been drinking from
    kind: reference
    targets: [glass-2]
    why: the glass with wine still in it is the one in use
  - text: salt or pepper, either's fine
    kind: alternative
    targets: [shaker-1, grinder-1]
  - text: pass me a condiment, any condiment, this chicken is bland
    kind: category
    targets: [shaker-1, grinder-1, bottle-2, bottle-3]
  - text: I want a red sauce that won't burn my mouth off
    kind: combined
    targets: [bottle-2]
    why: both sauces are red but the Tabasco is hot
  - text: is there anything to drink besides the wine?
    kind: negation
    targets: [pitcher-1]
  - text: pass the French's mustard, would you
    kind: brand
    targets: []
    why: there is no mustard on the table, only Heinz ketchup and Tabasco
objects:
  - {id: bottle-1, category: bottle, contents: red wine, position: [0.00, 0.55, 0.15]}
  - {id: glass-1, category: wine glass, state: empty, position: [-0.35, 0.25, 0.09]}
  - {id: glass-2, category: wine glass, contents: red wine, position: [0.35, 0.25, 0.09]}
  - {id: pitcher-1, category: pitcher, contents: water, position: [-0.15, 0.55, 0.12]}
  - {id: shaker-1, category: salt shaker, position: [0.12, 0.45, 0.04]}
  - {id: grinder-1, category: pepper grinder, position: [0.18, 0.46, 0.08]}
  - {id: bottle-2, category: bottle, brand: heinz, contents: ketchup, position: [0.26, 0.52, 0.10]}
  - {id: bottle-3, category: bottle, brand: tabasco, contents: hot sauce, position: [0.32, 0.50, 0.06]}
  - {id: bowl-1, category: bowl, contents: mashed potatoes, position: [-0.10, 0.38, 0.05]}
  - {id: plate-1, category: plate, contents: roast chicken, position: [0.05, 0.35, 0.04]}
  - {id: basket-1, category: basket, contents: bread rolls, position: [-0.40, 0.50, 0.06]}
  - {id: napkin-1, category: napkin, state: stack, material: paper, position: [0.50, 0.20, 0.02]}
