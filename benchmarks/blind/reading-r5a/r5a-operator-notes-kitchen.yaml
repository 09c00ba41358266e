name: r5a-operator-notes-kitchen
batch: "reading-r5a"
style: "operator-notes"
description: >
  Kitchen table, front edge = my side. Cutting board centre front. On board:
  chef's knife, blade pointing left; 2 onions, left one peeled. Left of board,
  ~20 cm: salt and pepper shakers, salt nearer to me. Directly behind board:
  steel pot, lid on, cooked rice inside. Right of pot: bowl with 3 eggs. Front
  right corner: folded tea towel.
requests:
  - text: the peeled onion
    targets: [onion-1]
  - text: give me an onion
    targets: [onion-1, onion-2]
  - text: pass the salt
    targets: [shaker-1]
  - text: the pot with the rice
    targets: [pot-1]
  - text: an egg
    targets: [egg-1, egg-2, egg-3]
  - text: hand me the knife, handle first
    targets: [knife-1]
objects:
  - {id: board-1, category: cutting board, position: [0.00, 0.15, 0.01]}
  - {id: knife-1, category: knife, position: [0.00, 0.10, 0.025], rests_on: board-1, kind: "chef's"}
  - {id: onion-1, category: onion, position: [-0.08, 0.19, 0.05], rests_on: board-1, state: peeled}
  - {id: onion-2, category: onion, position: [0.08, 0.19, 0.05], rests_on: board-1}
  - {id: shaker-1, category: shaker, position: [-0.32, 0.10, 0.05], contents: salt}
  - {id: shaker-2, category: shaker, position: [-0.32, 0.22, 0.05], contents: pepper}
  - {id: pot-1, category: pot, position: [0.00, 0.45, 0.08], material: steel, contents: rice}
  - {id: lid-1, category: lid, position: [0.00, 0.45, 0.16], rests_on: pot-1}
  - {id: bowl-1, category: bowl, position: [0.30, 0.45, 0.04]}
  - {id: egg-1, category: egg, position: [0.28, 0.44, 0.04], in: bowl-1}
  - {id: egg-2, category: egg, position: [0.32, 0.44, 0.04], in: bowl-1}
  - {id: egg-3, category: egg, position: [0.30, 0.47, 0.04], in: bowl-1}
  - {id: towel-1, category: tea towel, position: [0.50, 0.08, 0.01], state: folded}
