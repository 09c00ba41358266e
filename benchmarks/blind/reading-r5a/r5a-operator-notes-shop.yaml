name: r5a-operator-notes-shop
batch: "reading-r5a"
style: "operator-notes"
description: >
  Counter, seen from the till side. Front left: card reader, black, screen up.
  Immediately right of it: 2 receipt rolls, one standing on the other. Centre
  back: glass tip jar, roughly a third full of coins. Centre front: blue
  ballpoint pen, parallel to the edge. Back right: small open cardboard box
  containing 2 rolls of tape (1 clear, 1 brown). Front right: scissors,
  handles towards me. Nothing else on the counter.
requests:
  - text: the top receipt roll
    targets: [roll-2]
  - text: a receipt roll
    targets: [roll-1, roll-2]
  - text: pass the tip jar
    targets: [jar-1]
  - text: the brown tape
    targets: [tape-2]
  - text: I need a roll of tape
    targets: [tape-1, tape-2]
  - text: the pen
    targets: [pen-1]
  - text: scissors
    targets: [scissors-1]
objects:
  - {id: card-reader-1, category: card reader, position: [-0.45, 0.12, 0.02], color: black}
  - {id: roll-1, category: receipt roll, position: [-0.28, 0.12, 0.04]}
  - {id: roll-2, category: receipt roll, position: [-0.28, 0.12, 0.12], rests_on: roll-1}
  - {id: jar-1, category: tip jar, position: [0.00, 0.55, 0.07], material: glass, contents: coins}
  - {id: pen-1, category: pen, position: [0.00, 0.10, 0.005], color: blue, kind: ballpoint}
  - {id: box-1, category: box, position: [0.40, 0.55, 0.05], material: cardboard, state: open}
  - {id: tape-1, category: tape, position: [0.37, 0.55, 0.04], in: box-1, color: clear}
  - {id: tape-2, category: tape, position: [0.43, 0.55, 0.04], in: box-1, color: brown}
  - {id: scissors-1, category: scissors, position: [0.40, 0.12, 0.005]}
