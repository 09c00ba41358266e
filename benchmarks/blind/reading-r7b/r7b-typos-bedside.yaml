name: r7b-typos-bedside
batch: "reading-r7b"
style: "typos"
description: >
  On my bedsdie table: a lamp (its off), my phnoe, a glas of water, two books
  - the bottm one is a hardbak and the top one a paperbak - my glasess case
  with my glasses in it, and a littel pot of lip balm.
requests:
  - text: my glasses
    targets: [glasses-1]
  - text: the paperback
    targets: [book-2]
  - text: the hardback
    targets: [book-1]
  - text: the TV remote
    targets: []
  - text: the water
    targets: [glass-1]
  - text: the lip balm
    targets: [pot-1]
objects:
  - id: lamp-1
    category: lamp
    position: [0.0, 0.35, 0.15]
    state: "off"
  - id: phone-1
    category: phone
    position: [0.15, 0.15, 0.005]
  - id: glass-1
    category: glass
    position: [-0.12, 0.20, 0.05]
    contents: water
  - id: book-1
    category: book
    position: [-0.15, 0.08, 0.02]
    kind: hardback
  - id: book-2
    category: book
    position: [-0.15, 0.08, 0.045]
    rests_on: book-1
    kind: paperback
  - id: case-1
    category: glasses case
    position: [0.12, 0.28, 0.015]
  - id: glasses-1
    category: glasses
    position: [0.12, 0.28, 0.015]
    in: case-1
  - id: pot-1
    category: pot
    position: [0.05, 0.10, 0.01]
    contents: lip balm
