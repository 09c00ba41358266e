name: r5b-typos-kitchen
batch: "reading-r5b"
style: "typos"
description: >
  theres a cuttign board with a knife on it and half an onoin. also a glass of
  watter, the salt grinder, a sauce pan with the lid of, two lemmons and a green
  appel. the knife is realy sharp so be carefull
requests:
  - text: the knife
    targets: [knife-1]
  - text: a lemon
    targets: [lemon-1, lemon-2]
  - text: the cutting board
    targets: [board-1]
  - text: the green apple
    targets: [apple-1]
  - text: the water
    targets: [glass-1]
  - text: the saucepan
    targets: [pan-1]
objects:
  - {id: board-1, category: cutting board, position: [0.00, 0.15, 0.01]}
  - {id: knife-1, category: knife, position: [0.03, 0.13, 0.025], rests_on: board-1, state: sharp}
  - {id: onion-1, category: onion, position: [-0.06, 0.17, 0.04], rests_on: board-1, state: half}
  - {id: glass-1, category: glass, position: [-0.30, 0.30, 0.06], contents: water}
  - {id: grinder-1, category: salt grinder, position: [-0.15, 0.45, 0.08]}
  - {id: pan-1, category: saucepan, position: [0.30, 0.40, 0.06], lid: "off"}
  - {id: lemon-1, category: lemon, position: [0.25, 0.15, 0.03]}
  - {id: lemon-2, category: lemon, position: [0.32, 0.16, 0.03]}
  - {id: apple-1, category: apple, position: [0.40, 0.25, 0.04], color: green}
