name: r6a-operator-notes-shop-counter
batch: "reading-r6a"
style: "operator-notes"
description: >
  Counter, shop front. Cash register back right. Card reader directly in front of the register,
  screen facing the customer side. Three folded paper bags stacked flat, left of centre. Glass jar
  of lollipops, closed, front left corner. Two spare receipt rolls standing upright between the
  bags and the register. Brass bell front centre; one black pen lying just behind it.
requests:
  - text: "a paper bag"
    targets: [bag-1, bag-2, bag-3]
  - text: "the top bag"
    targets: [bag-3]
  - text: "the lollipops"
    targets: [jar-1]
  - text: "the left receipt roll"
    targets: [roll-1]
  - text: "a receipt roll"
    targets: [roll-1, roll-2]
  - text: "the pen"
    targets: [pen-1]
  - text: "the bell"
    targets: [bell-1]
objects:
  - id: register-1
    category: cash register
    position: [0.4, 0.6, 0.12]
  - id: reader-1
    category: card reader
    position: [0.4, 0.35, 0.03]
  - id: bag-1
    category: paper bag
    position: [-0.12, 0.4, 0.003]
    state: folded
  - id: bag-2
    category: paper bag
    position: [-0.12, 0.4, 0.009]
    rests_on: bag-1
    state: folded
  - id: bag-3
    category: paper bag
    position: [-0.12, 0.4, 0.015]
    rests_on: bag-2
    state: folded
  - id: jar-1
    category: jar
    position: [-0.45, 0.1, 0.1]
    material: glass
    contents: lollipops
    state: closed
  - id: roll-1
    category: receipt roll
    position: [0.1, 0.45, 0.04]
    state: upright
  - id: roll-2
    category: receipt roll
    position: [0.18, 0.45, 0.04]
    state: upright
  - id: bell-1
    category: bell
    position: [0.0, 0.1, 0.03]
    material: brass
  - id: pen-1
    category: pen
    position: [0.0, 0.2, 0.005]
    color: black
