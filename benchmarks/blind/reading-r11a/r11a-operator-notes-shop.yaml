name: r11a-operator-notes-shop
batch: "reading-r11a"
style: "operator-notes"
description: >
  Shop counter, staff side. Left end: card reader, docked. Immediately right of
  reader: 1 roll of receipt paper, spare, still in wrapper. Centre, mid-depth: glass
  jar of lollipops, lid on. In front of jar: 2 pens lying flat, blue on the left, red
  on the right. Right of centre: small brass bell. Right end, back: stack of 3 paper
  bags, folded flat. Right end, front: scissors. Nothing else on counter.
requests:
  - text: "the red pen"
    targets: [pen-2]
  - text: "a pen"
    targets: [pen-1, pen-2]
  - text: "the top paper bag"
    targets: [bag-3]
  - text: "give me a paper bag"
    targets: [bag-1, bag-2, bag-3]
  - text: "the lollipop jar"
    targets: [jar-1]
  - text: "the bell"
    targets: [bell-1]
  - text: "pass me the stapler"
    targets: []
objects:
  - id: reader-1
    category: card reader
    position: [-0.55, 0.35, 0.04]
    state: docked
  - id: roll-1
    category: roll
    position: [-0.38, 0.35, 0.03]
    contents: receipt paper
    kind: spare
    state: wrapped
  - id: jar-1
    category: jar
    position: [0.0, 0.4, 0.1]
    material: glass
    contents: lollipops
    lid: "on"
  - id: pen-1
    category: pen
    position: [-0.04, 0.2, 0.005]
    color: blue
  - id: pen-2
    category: pen
    position: [0.04, 0.2, 0.005]
    color: red
  - id: bell-1
    category: bell
    position: [0.22, 0.35, 0.03]
    size: small
    material: brass
  - id: bag-1
    category: paper bag
    position: [0.5, 0.6, 0.003]
    material: paper
    state: folded
  - id: bag-2
    category: paper bag
    position: [0.5, 0.6, 0.008]
    rests_on: bag-1
    material: paper
    state: folded
  - id: bag-3
    category: paper bag
    position: [0.5, 0.6, 0.013]
    rests_on: bag-2
    material: paper
    state: folded
  - id: scissors-1
    category: scissors
    position: [0.5, 0.15, 0.008]
