name: r8b-operator-notes-shop-counter
batch: "reading-r8b"
style: "operator-notes"
description: >
  Shop counter, operator standing on the till side. Till: back right. Card
  reader: directly in front of the till, slightly to its left. Front left: a
  shallow tray holding 5 keyrings, 2 red and 3 black, red ones on the left
  of the tray. Centre: spare receipt roll lying on its side, with a biro laid
  across the top of it. Back left: charity collection tin. Small brass bell
  to the right of the card reader, near the front.
requests:
  - text: a red keyring
    targets: [keyring-1, keyring-2]
  - text: hand me a keyring
    targets: [keyring-1, keyring-2, keyring-3, keyring-4, keyring-5]
  - text: the pen
    targets: [pen-1]
  - text: the spare receipt roll
    targets: [roll-1]
  - text: ring the bell, bring it here
    targets: [bell-1]
  - text: pass me the card machine
    targets: [card-reader-1]
objects:
  - id: till-1
    category: till
    position: [0.4, 0.6, 0.12]
  - id: card-reader-1
    category: card reader
    position: [0.3, 0.35, 0.03]
  - id: tray-1
    category: tray
    position: [-0.35, 0.15, 0.01]
  - id: keyring-1
    category: keyring
    color: red
    in: tray-1
    position: [-0.42, 0.15, 0.015]
  - id: keyring-2
    category: keyring
    color: red
    in: tray-1
    position: [-0.38, 0.15, 0.015]
  - id: keyring-3
    category: keyring
    color: black
    in: tray-1
    position: [-0.34, 0.15, 0.015]
  - id: keyring-4
    category: keyring
    color: black
    in: tray-1
    position: [-0.3, 0.15, 0.015]
  - id: keyring-5
    category: keyring
    color: black
    in: tray-1
    position: [-0.26, 0.15, 0.015]
  - id: roll-1
    category: receipt roll
    state: spare
    position: [0.0, 0.35, 0.03]
  - id: pen-1
    category: pen
    kind: biro
    rests_on: roll-1
    position: [0.0, 0.35, 0.065]
  - id: tin-1
    category: tin
    kind: charity collection
    position: [-0.4, 0.6, 0.07]
  - id: bell-1
    category: bell
    material: brass
    size: small
    position: [0.45, 0.15, 0.03]
