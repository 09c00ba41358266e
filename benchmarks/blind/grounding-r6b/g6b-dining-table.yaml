name: g6b-dining-table
batch: "grounding-r6b"
description: >
  The dining table is set for dinner: a bowl of mashed potatoes, a platter of
  roast chicken, a gravy boat full of gravy, a salt shaker, a pepper grinder, a
  bottle of Heinz ketchup, a glass of red wine, a glass of water, a pitcher of
  lemonade, a basket with three bread rolls, a dish of butter with a butter
  knife beside it, and a stack of paper napkins.
requests:
  - text: "Could someone pass the seasoning?"
    kind: category
    targets: [shaker-1, grinder-1]
  - text: "Which of these has alcohol in it?"
    kind: property
    targets: [glass-1]
  - text: "I've got gravy all over my fingers."
    kind: need
    targets: [napkin-1]
  - text: "Something to drink that won't get me tipsy, I'm driving."
    kind: negation
    targets: [glass-2, pitcher-1]
  - text: "A roll or a bit more potato, either's fine."
    kind: alternative
    targets: [basket-1, bowl-1]
  - text: "Anyone seen the Tabasco?"
    kind: brand
    targets: []
    why: There is no Tabasco or other hot sauce on the table.
  - text: "What do I spread the butter with?"
    kind: use
    targets: [knife-1]
  - text: "Something sweet to drink, but nothing alcoholic."
    kind: combined
    targets: [pitcher-1]
    why: The lemonade is sweet; the wine is alcoholic and the water is not sweet.
objects:
  - id: bowl-1
    category: bowl
    contents: mashed potatoes
    position: [-0.30, 0.45, 0.05]
  - id: platter-1
    category: platter
    contents: roast chicken
    position: [0.00, 0.55, 0.06]
  - id: gravyboat-1
    category: gravy boat
    contents: gravy
    position: [0.18, 0.45, 0.05]
  - id: shaker-1
    category: salt shaker
    position: [0.30, 0.35, 0.05]
  - id: grinder-1
    category: pepper grinder
    position: [0.34, 0.36, 0.08]
  - id: bottle-1
    category: bottle
    brand: heinz
    contents: ketchup
    position: [0.42, 0.50, 0.10]
  - id: glass-1
    category: glass
    contents: red wine
    position: [-0.20, 0.20, 0.08]
  - id: glass-2
    category: glass
    contents: water
    position: [-0.10, 0.22, 0.06]
  - id: pitcher-1
    category: pitcher
    contents: lemonade
    position: [-0.45, 0.60, 0.12]
  - id: basket-1
    category: basket
    contents: bread rolls
    count: 3
    position: [0.10, 0.30, 0.05]
  - id: dish-1
    category: butter dish
    contents: butter
    position: [0.25, 0.20, 0.03]
  - id: knife-1
    category: butter knife
    position: [0.31, 0.18, 0.01]
  - id: napkin-1
    category: napkin
    kind: paper
    quantity: stack
    position: [0.48, 0.15, 0.02]
