name: r14a-operator-notes-till
batch: "reading-r14a"
style: "operator-notes"
description: >
  Shop counter, operator facing the till from the customer side. Cash
  register: centre, back edge. Card reader: directly left of the register.
  Service bell: right of the register, approx. 15 cm away. Front left: 3 paper
  bags stacked flat, folded. Front centre: receipt pad with a black pen lying
  on it. Front right: glass tip jar, a few coins inside. Handheld barcode
  scanner far right, on its side.
requests:
  - text: a paper bag
    targets: [bag-1, bag-2, bag-3]
  - text: the bag on top
    targets: [bag-3]
  - text: the pen
    targets: [pen-1]
  - text: give me the receipt pad
    targets: [pad-1]
  - text: the tip jar
    targets: [jar-1]
  - text: the scanner
    targets: [scanner-1]
objects:
  - id: register-1
    category: cash register
    position: [0.0, 0.60, 0.10]
  - id: reader-1
    category: card reader
    position: [-0.25, 0.58, 0.03]
  - id: bell-1
    category: bell
    position: [0.20, 0.58, 0.03]
    kind: service
  - id: bag-1
    category: paper bag
    position: [-0.35, 0.18, 0.002]
    state: folded
  - id: bag-2
    category: paper bag
    position: [-0.35, 0.18, 0.006]
    rests_on: bag-1
    state: folded
  - id: bag-3
    category: paper bag
    position: [-0.35, 0.18, 0.010]
    rests_on: bag-2
    state: folded
  - id: pad-1
    category: receipt pad
    position: [0.0, 0.18, 0.005]
  - id: pen-1
    category: pen
    position: [0.0, 0.18, 0.015]
    rests_on: pad-1
    color: black
  - id: jar-1
    category: jar
    position: [0.30, 0.18, 0.06]
    kind: tip
    material: glass
    contents: coins
  - id: scanner-1
    category: barcode scanner
    position: [0.50, 0.35, 0.03]
    kind: handheld
    state: on its side
