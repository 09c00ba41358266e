name: r12b-operator-notes-kitchen
batch: "reading-r12b"
style: "operator-notes"
description: >
  Kitchen island, operator side. Cutting board centred, approx 0.3 m from the
  front edge. On the board: one whole onion (left), one halved onion (right),
  chef's knife between them, blade pointing left. Left of board: two red
  tomatoes and one green tomato, in a line, green one furthest back. Right of
  board: olive oil bottle, upright. Back right: pot, lid on, contains rice.
  Front right corner: dish towel, folded.
requests:
  - text: the halved onion
    targets: [onion-2]
  - text: get me an onion
    targets: [onion-1, onion-2]
  - text: a red tomato
    targets: [tomato-1, tomato-2]
  - text: bring me the rice
    targets: [pot-1]
  - text: pass me the lid
    targets: [lid-1]
  - text: a clove of garlic
    targets: []
objects:
  - id: board-1
    category: cutting board
    position: [0.0, 0.3, 0.01]
  - id: onion-1
    category: onion
    position: [-0.08, 0.3, 0.05]
    rests_on: board-1
    state: whole
  - id: onion-2
    category: onion
    position: [0.08, 0.3, 0.04]
    rests_on: board-1
    state: halved
  - id: knife-1
    category: knife
    position: [0.0, 0.3, 0.025]
    rests_on: board-1
    kind: chef's
  - id: tomato-1
    category: tomato
    position: [-0.35, 0.2, 0.035]
    color: red
  - id: tomato-2
    category: tomato
    position: [-0.35, 0.3, 0.035]
    color: red
  - id: tomato-3
    category: tomato
    position: [-0.35, 0.4, 0.035]
    color: green
  - id: bottle-1
    category: bottle
    position: [0.3, 0.3, 0.14]
    contents: olive oil
    state: upright
  - id: pot-1
    category: pot
    position: [0.4, 0.65, 0.08]
    contents: rice
  - id: lid-1
    category: lid
    position: [0.4, 0.65, 0.17]
    rests_on: pot-1
  - id: towel-1
    category: dish towel
    position: [0.5, 0.08, 0.01]
    state: folded
