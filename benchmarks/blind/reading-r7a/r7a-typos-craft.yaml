name: r7a-typos-craft
batch: "reading-r7a"
style: "typos"
description: >
  craft tabel for the weekend: a pot of glittr, three felt tip pens (red, gren, purpel), a pad of colourd paper, the hot glue gun (unpluged!!) and a role of washi tape with flowers on it.
  the sissors are under the paper pad, sory
requests:
  - text: the green pen
    targets: [pen-2]
  - text: a felt tip
    targets: [pen-1, pen-2, pen-3]
  - text: I need the scissors
    targets: [scissors-1]
  - text: pass the glitter
    targets: [pot-1]
  - text: the washi tape
    targets: [tape-1]
  - text: the stapler
    targets: []
objects:
  - id: pot-1
    category: pot
    contents: glitter
    position: [-0.40, 0.45, 0.03]
  - id: pen-1
    category: felt tip pen
    color: red
    position: [-0.20, 0.15, 0.01]
  - id: pen-2
    category: felt tip pen
    color: green
    position: [-0.15, 0.16, 0.01]
  - id: pen-3
    category: felt tip pen
    color: purple
    position: [-0.10, 0.15, 0.01]
  - id: scissors-1
    category: scissors
    position: [0.15, 0.35, 0.008]
  - id: pad-1
    category: paper pad
    kind: coloured
    position: [0.15, 0.35, 0.025]
    rests_on: scissors-1
  - id: gun-1
    category: glue gun
    kind: hot
    state: unplugged
    position: [0.45, 0.55, 0.05]
  - id: tape-1
    category: tape
    kind: washi
    pattern: flowers
    position: [0.40, 0.20, 0.02]
