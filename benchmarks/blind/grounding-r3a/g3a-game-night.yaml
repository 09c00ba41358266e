name: "g3a-game-night"
batch: "grounding-r3a"
description: >
  A living-room coffee table on game night: a bowl of buttered popcorn, a bag
  of Snyder's pretzels, a bag of M&M's, a bottle of Corona, a can of Bud Light,
  a can of Pepsi, a TV remote, a deck of cards, a pair of dice, a stack of
  coasters and a game controller.
requests:
  - text: "I'm peckish, got something to munch on?"
    kind: "category"
    targets: ["popcorn-1", "pretzels-1", "candy-1"]
  - text: "a drink, anything but the pepsi"
    kind: "negation"
    targets: ["beer-1", "beer-2"]
  - text: "a salty snack would be great"
    kind: "combined"
    targets: ["popcorn-1", "pretzels-1"]
    why: "buttered popcorn and pretzels are salty; M&M's are sweet"
  - text: "it's way too loud, I need to turn it down"
    kind: "need"
    targets: ["remote-1"]
  - text: "cards or dice, we'll play whatever"
    kind: "alternative"
    targets: ["cards-1", "dice-1"]
  - text: "can you pass that candy you opened a minute ago"
    kind: "reference"
    targets: ["candy-1"]
objects:
  - id: "popcorn-1"
    category: "bowl"
    contents: "popcorn"
    kind: "buttered"
    position: [0.0, 0.35, 0.05]
  - id: "pretzels-1"
    category: "bag"
    brand: "snyder's"
    contents: "pretzels"
    position: [-0.25, 0.4, 0.05]
  - id: "candy-1"
    category: "bag"
    brand: "m&m's"
    contents: "chocolate candy"
    state: "open"
    position: [0.2, 0.4, 0.03]
  - id: "beer-1"
    category: "bottle"
    brand: "corona"
    contents: "beer"
    position: [-0.45, 0.25, 0.1]
  - id: "beer-2"
    category: "can"
    brand: "bud light"
    position: [0.45, 0.25, 0.06]
  - id: "pepsi-1"
    category: "can"
    brand: "pepsi"
    position: [0.35, 0.55, 0.06]
  - id: "remote-1"
    category: "tv remote"
    position: [-0.1, 0.15, 0.01]
  - id: "cards-1"
    category: "deck of cards"
    position: [0.15, 0.15, 0.01]
  - id: "dice-1"
    category: "dice"
    position: [0.25, 0.2, 0.01]
  - id: "coasters-1"
    category: "coasters"
    position: [-0.45, 0.55, 0.01]
  - id: "controller-1"
    category: "game controller"
    position: [-0.2, 0.6, 0.03]
