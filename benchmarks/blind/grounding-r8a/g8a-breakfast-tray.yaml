name: g8a-breakfast-tray
batch: "grounding-r8a"
description: >
  A breakfast-in-bed tray with a plate of two fried eggs and a slice of toast,
  a small jar of Bonne Maman strawberry jam, a butter dish, a glass of orange
  juice, a cup of black coffee, a little pitcher of milk, a bowl of
  blueberries, a spoon, a butter knife, and a small vase
  with a single rose in it.
requests:
  - text: What can I spread the jam with?
    kind: use
    targets: [knife-1]
  - text: Pass the Bonne Maman, love.
    kind: brand
    targets: [jar-1]
  - text: I fancy something fruity.
    kind: property
    targets: [jar-1, glass-1, bowl-1]
    why: strawberry jam, orange juice and blueberries are all fruity
  - text: A drink that isn't coffee, please.
    kind: negation
    targets: [glass-1]
    why: the little pitcher of milk is there for the coffee, not to drink from
  - text: This coffee is way too bitter.
    kind: need
    targets: [pitcher-1]
  - text: That rose, bring it closer so I can smell it.
    kind: reference
    targets: [rose-1]
  - text: some fruit
    kind: category
    targets: [bowl-1]
    why: the jam and the juice are made from fruit but aren't fruit themselves
  - text: Toast or eggs, whichever you grab first.
    kind: alternative
    targets: [toast-1, egg-1, egg-2]
objects:
  - {id: plate-1, category: plate, position: [0.00, 0.30, 0.01]}
  - {id: egg-1, category: egg, state: fried, in: plate-1, position: [-0.04, 0.30, 0.02]}
  - {id: egg-2, category: egg, state: fried, in: plate-1, position: [0.03, 0.32, 0.02]}
  - {id: toast-1, category: toast, in: plate-1, position: [0.05, 0.26, 0.02]}
  - {id: jar-1, category: jar, brand: bonne maman, contents: jam, flavor: strawberry, size: small, position: [-0.25, 0.40, 0.04]}
  - {id: dish-1, category: butter dish, contents: butter, position: [-0.15, 0.45, 0.03]}
  - {id: glass-1, category: glass, contents: orange juice, position: [0.25, 0.45, 0.07]}
  - {id: cup-1, category: cup, contents: black coffee, position: [0.30, 0.25, 0.05]}
  - {id: pitcher-1, category: pitcher, contents: milk, size: small, position: [0.38, 0.32, 0.05]}
  - {id: bowl-1, category: bowl, contents: blueberries, position: [-0.30, 0.22, 0.03]}
  - {id: spoon-1, category: spoon, position: [0.15, 0.12, 0.01]}
  - {id: knife-1, category: butter knife, position: [0.18, 0.14, 0.01]}
  - {id: vase-1, category: vase, size: small, position: [0.35, 0.58, 0.08]}
  - {id: rose-1, category: rose, in: vase-1, position: [0.35, 0.58, 0.18]}
