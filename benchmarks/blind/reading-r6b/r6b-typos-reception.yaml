name: r6b-typos-reception
batch: "reading-r6b"
style: "typos"
description: >
  Recepton desk. Computer monitor at the back, the keybaord in front of it, and
  a little bell on the rigth for vistors to ring. Theres a bowl of sweets (mostly
  just the red ones left lol) and the visiters book lying open with a pen on
  top of it. Vase of tulips, yelow and red, on the left corner. Also 2 cups of
  coffe, one is mine (the one with lipstick on it) and the other ones Daves.
requests:
  - text: the pen
    targets: [pen-1]
  - text: the visitors book
    targets: [book-1]
  - text: my coffee
    targets: [cup-1]
  - text: a coffee
    targets: [cup-1, cup-2]
  - text: the sweets
    targets: [bowl-1]
  - text: Dave's cup
    targets: [cup-2]
objects:
  - id: monitor-1
    category: monitor
    position: [0.00, 0.60, 0.20]
  - id: keyboard-1
    category: keyboard
    position: [0.00, 0.35, 0.015]
  - id: bell-1
    category: bell
    position: [0.45, 0.20, 0.03]
    size: little
  - id: bowl-1
    category: bowl
    position: [0.25, 0.40, 0.03]
    contents: sweets
  - id: book-1
    category: visitors book
    position: [0.20, 0.12, 0.01]
    state: open
  - id: pen-1
    category: pen
    position: [0.20, 0.12, 0.025]
    rests_on: book-1
  - id: vase-1
    category: vase
    position: [-0.45, 0.55, 0.15]
    contents: tulips
    flower_color: yellow and red
  - id: cup-1
    category: cup
    position: [-0.20, 0.20, 0.05]
    contents: coffee
    owner: me
    pattern: lipstick
  - id: cup-2
    category: cup
    position: [-0.10, 0.22, 0.05]
    contents: coffee
    owner: dave
