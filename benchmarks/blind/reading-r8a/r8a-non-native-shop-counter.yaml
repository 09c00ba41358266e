name: r8a-non-native-shop-counter
batch: "reading-r8a"
style: "non-native"
description: >
  At counter of my shop: the cash register is on the right side, is big. In front of it small tray
  for coins, with some coins inside. On left I keep three jars of sweets, the sweets is different,
  lemon, cherry and mint, from left side to right. Between is the card machine and a roll of
  receipt paper, new one. Also calculator, very old, two buttons is missing. And the bell for
  customer to ring, it is silver.
requests:
  - text: the mint sweets
    targets: [jar-3]
  - text: give me a jar of sweets
    targets: [jar-1, jar-2, jar-3]
  - text: the middle jar
    targets: [jar-2]
  - text: pass the bell
    targets: [bell-1]
  - text: I need the card machine
    targets: [card-machine-1]
  - text: hand me a pen
    targets: []
objects:
  - {id: register-1, category: cash register, position: [0.38, 0.50, 0.12], size: big}
  - {id: tray-1, category: tray, position: [0.38, 0.22, 0.01], contents: coins, size: small}
  - {id: jar-1, category: jar, position: [-0.45, 0.45, 0.08], contents: sweets, flavor: lemon}
  - {id: jar-2, category: jar, position: [-0.35, 0.45, 0.08], contents: sweets, flavor: cherry}
  - {id: jar-3, category: jar, position: [-0.25, 0.45, 0.08], contents: sweets, flavor: mint}
  - {id: card-machine-1, category: card machine, position: [0.00, 0.35, 0.03]}
  - {id: roll-1, category: roll, position: [0.12, 0.40, 0.04], contents: receipt paper, state: new}
  - {id: calculator-1, category: calculator, position: [-0.05, 0.18, 0.01], state: old}
  - {id: bell-1, category: bell, position: [0.15, 0.15, 0.04], color: silver}
