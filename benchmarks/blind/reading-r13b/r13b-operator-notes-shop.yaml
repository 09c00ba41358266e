name: r13b-operator-notes-shop
batch: "reading-r13b"
style: "operator-notes"
description: >
  Shop counter, approx 1.2 m wide. Front row, left to right: card reader; one spare
  receipt roll; tip jar with coins in it. Back row, left to right: cash register;
  stack of three flat brown paper bags; bowl of mints. One black pen lying on
  the top bag. Calculator at the far right edge, face down. No other items.
requests:
  - text: pass me the card machine
    targets: [reader-1]
  - text: a paper bag
    targets: [bag-1, bag-2, bag-3]
  - text: the bag at the bottom of the stack
    targets: [bag-1]
  - text: grab the pen
    targets: [pen-1]
  - text: the mints
    targets: [bowl-1]
  - text: the calculator
    targets: [calc-1]
objects:
  - id: reader-1
    category: card reader
    position: [-0.40, 0.15, 0.02]
  - id: roll-1
    category: receipt roll
    position: [-0.05, 0.15, 0.04]
    state: spare
  - id: jar-1
    category: jar
    position: [0.30, 0.15, 0.07]
    kind: tip
    contents: coins
  - id: register-1
    category: cash register
    position: [-0.35, 0.50, 0.12]
  - id: bag-1
    category: paper bag
    position: [0.00, 0.50, 0.002]
    color: brown
    state: flat
  - id: bag-2
    category: paper bag
    position: [0.00, 0.50, 0.006]
    rests_on: bag-1
    color: brown
    state: flat
  - id: bag-3
    category: paper bag
    position: [0.00, 0.50, 0.010]
    rests_on: bag-2
    color: brown
    state: flat
  - id: pen-1
    category: pen
    position: [0.00, 0.50, 0.016]
    rests_on: bag-3
    color: black
  - id: bowl-1
    category: bowl
    position: [0.30, 0.50, 0.03]
    contents: mints
  - id: calc-1
    category: calculator
    position: [0.57, 0.35, 0.01]
    state: face down
