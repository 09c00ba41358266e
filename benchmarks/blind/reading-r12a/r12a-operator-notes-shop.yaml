name: r12a-operator-notes-shop
batch: "reading-r12a"
style: "operator-notes"
description: >
  Shop counter, pre-opening check. Cash register: back right. Card reader:
  directly left of the register. Front left: small wicker basket with 5
  keyrings in it (3 red, 2 black). Front centre: spare receipt roll,
  unopened. Back left: 3 paper bags, folded flat, stacked on each other.
  Front right: 1 pen, cap missing.
requests:
  - text: a red keyring
    targets: [keyring-1, keyring-2, keyring-3]
  - text: one of the black keyrings
    targets: [keyring-4, keyring-5]
  - text: the top paper bag
    targets: [bag-3]
  - text: give me a paper bag
    targets: [bag-1, bag-2, bag-3]
  - text: the card reader
    targets: [reader-1]
  - text: the spare receipt roll
    targets: [roll-1]
objects:
  - id: register-1
    category: cash register
    position: [0.4, 0.6, 0.12]
  - id: reader-1
    category: card reader
    position: [0.18, 0.6, 0.03]
  - id: basket-1
    category: basket
    position: [-0.4, 0.15, 0.05]
    material: wicker
  - id: keyring-1
    category: keyring
    position: [-0.42, 0.14, 0.03]
    in: basket-1
    color: red
  - id: keyring-2
    category: keyring
    position: [-0.4, 0.16, 0.03]
    in: basket-1
    color: red
  - id: keyring-3
    category: keyring
    position: [-0.38, 0.14, 0.035]
    in: basket-1
    color: red
  - id: keyring-4
    category: keyring
    position: [-0.41, 0.17, 0.04]
    in: basket-1
    color: black
  - id: keyring-5
    category: keyring
    position: [-0.39, 0.13, 0.04]
    in: basket-1
    color: black
  - id: roll-1
    category: receipt roll
    position: [0.0, 0.15, 0.03]
    state: unopened
  - id: bag-1
    category: paper bag
    position: [-0.4, 0.6, 0.003]
    state: folded
  - id: bag-2
    category: paper bag
    position: [-0.4, 0.6, 0.009]
    rests_on: bag-1
    state: folded
  - id: bag-3
    category: paper bag
    position: [-0.4, 0.6, 0.015]
    rests_on: bag-2
    state: folded
  - id: pen-1
    category: pen
    position: [0.4, 0.15, 0.005]
    state: uncapped
