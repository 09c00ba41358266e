name: g9a-picnic
batch: "grounding-r9a"
description: >
  A picnic blanket with a thermos of iced lemonade, two cans of Heineken, a
  bottle of Evian, a bag of Lay's crisps, a punnet of strawberries, a wedge of
  cheddar, a cheese knife, a tube of sunscreen, a can of bug spray, and a
  frisbee.
requests:
  - text: something to snack on
    kind: category
    targets: [crisps-1, punnet-1, cheese-1]
  - text: the mozzies are eating me alive
    kind: need
    targets: [spray-1]
  - text: a beer
    kind: category
    targets: [can-1, can-2]
  - text: can you pass me the Evian
    kind: brand
    targets: [bottle-1]
  - text: I'm driving, so nothing alcoholic, but I'm parched
    kind: combined
    targets: [thermos-1, bottle-1]
  - text: that red fruit, can I have some
    kind: reference
    targets: [punnet-1]
  - text: some crisps or a bit of cheese
    kind: alternative
    targets: [crisps-1, cheese-1]
objects:
  - {id: thermos-1, category: thermos, contents: lemonade, state: cold, position: [-0.50, 0.30, 0.12]}
  - {id: can-1, category: can, brand: heineken, contents: beer, position: [-0.35, 0.35, 0.06]}
  - {id: can-2, category: can, brand: heineken, contents: beer, position: [-0.30, 0.40, 0.06]}
  - {id: bottle-1, category: bottle, brand: evian, contents: water, position: [-0.15, 0.30, 0.12]}
  - {id: crisps-1, category: bag of crisps, brand: lay's, position: [0.00, 0.25, 0.05]}
  - {id: punnet-1, category: punnet, contents: strawberries, position: [0.15, 0.30, 0.04]}
  - {id: cheese-1, category: cheese, kind: cheddar, position: [0.25, 0.35, 0.03]}
  - {id: knife-1, category: cheese knife, position: [0.30, 0.30, 0.01]}
  - {id: sunscreen-1, category: sunscreen, position: [0.40, 0.20, 0.03]}
  - {id: spray-1, category: bug spray, position: [0.50, 0.25, 0.08]}
  - {id: frisbee-1, category: frisbee, position: [0.60, 0.45, 0.01]}
