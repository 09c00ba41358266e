name: r10b-typos-kitchen
batch: "reading-r10b"
style: "typos"
description: >
  Theres a cuttign board in the midle of the table with half an onoin on it
  and a big knife lying next to the onion, also on the board. To the rigth is a
  bowl of tomatos, three of them, one is kinda squished. A bottel of olive
  oil behind the board and the salt grindr next to it. Theres a dishtowl
  hanging off the edge on the left side.
requests:
  - text: the cutting board
    targets: [board-1]
  - text: grab me a tomato
    targets: [tomato-1, tomato-2, tomato-3]
  - text: the squashed tomato
    targets: [tomato-3]
  - text: the olive oil
    targets: [bottle-1]
  - text: the big knife
    targets: [knife-1]
  - text: salt please
    targets: [grinder-1]
  - text: the tea towel
    targets: [towel-1]
objects:
  - id: board-1
    category: cutting board
    position: [0.0, 0.35, 0.01]
  - id: onion-1
    category: onion
    position: [-0.05, 0.35, 0.04]
    rests_on: board-1
    state: half
  - id: knife-1
    category: knife
    position: [0.06, 0.33, 0.025]
    rests_on: board-1
    size: big
  - id: bowl-1
    category: bowl
    position: [0.35, 0.35, 0.04]
  - id: tomato-1
    category: tomato
    position: [0.33, 0.34, 0.05]
    in: bowl-1
  - id: tomato-2
    category: tomato
    position: [0.37, 0.36, 0.05]
    in: bowl-1
  - id: tomato-3
    category: tomato
    position: [0.35, 0.38, 0.06]
    in: bowl-1
    state: squished
  - id: bottle-1
    category: bottle
    position: [-0.05, 0.65, 0.13]
    contents: olive oil
  - id: grinder-1
    category: salt grinder
    position: [0.08, 0.65, 0.08]
    contents: salt
  - id: towel-1
    category: dish towel
    position: [-0.55, 0.3, 0.0]
    state: hanging off the edge
