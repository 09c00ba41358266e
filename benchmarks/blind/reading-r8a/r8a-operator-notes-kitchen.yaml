name: r8a-operator-notes-kitchen
batch: "reading-r8a"
style: "operator-notes"
description: >
  Kitchen table, 12 items. Along back edge, L to R: flour canister, sugar canister, coffee canister;
  all steel, all closed. Front left: cutting board; on it a peeled onion (left) and a chef's knife
  (right, blade pointing away). Front centre: mixing bowl, 3 eggs inside. Front right, side by side:
  wooden spoon, then red silicone spatula further right.
requests:
  - text: the sugar
    targets: [canister-2]
  - text: an egg
    targets: [egg-1, egg-2, egg-3]
  - text: hand me the cutting board
    targets: [board-1]
  - text: the red spatula
    targets: [spatula-1]
  - text: the middle canister
    targets: [canister-2]
  - text: pass the onion
    targets: [onion-1]
objects:
  - {id: canister-1, category: canister, position: [-0.25, 0.70, 0.09], contents: flour, material: steel, state: closed}
  - {id: canister-2, category: canister, position: [0.00, 0.70, 0.09], contents: sugar, material: steel, state: closed}
  - {id: canister-3, category: canister, position: [0.25, 0.70, 0.09], contents: coffee, material: steel, state: closed}
  - {id: board-1, category: cutting board, position: [-0.30, 0.25, 0.01]}
  - {id: onion-1, category: onion, position: [-0.36, 0.25, 0.05], rests_on: board-1, state: peeled}
  - {id: knife-1, category: knife, position: [-0.24, 0.25, 0.025], rests_on: board-1, kind: chef's}
  - {id: bowl-1, category: mixing bowl, position: [0.00, 0.25, 0.06]}
  - {id: egg-1, category: egg, position: [-0.03, 0.24, 0.04], in: bowl-1}
  - {id: egg-2, category: egg, position: [0.03, 0.24, 0.04], in: bowl-1}
  - {id: egg-3, category: egg, position: [0.00, 0.28, 0.04], in: bowl-1}
  - {id: spoon-1, category: spoon, position: [0.30, 0.22, 0.01], material: wooden}
  - {id: spatula-1, category: spatula, position: [0.40, 0.22, 0.01], material: silicone, color: red}
