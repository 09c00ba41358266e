name: r13a-non-native-dinner
batch: "reading-r13a"
style: "non-native"
description: >
  For the dinner the table is prepared already. In the middle stand one big pot
  with soup, the lid is on it. Left from pot is bread on wooden board, with
  knife for bread also on the board. Four plates, deep ones, and every plate have
  spoon on his right side. Bottle of wine red, open, and two glass near it. Salt
  and pepper is together next to the bottle.
requests:
  - text: "the soup"
    targets: [pot-1]
  - text: "give me a spoon"
    targets: [spoon-1, spoon-2, spoon-3, spoon-4]
  - text: "a plate"
    targets: [plate-1, plate-2, plate-3, plate-4]
  - text: "the bread knife"
    targets: [knife-1]
  - text: "the wine"
    targets: [bottle-1]
  - text: "pepper"
    targets: [pepper-1]
objects:
  - id: pot-1
    category: pot
    position: [0.00, 0.50, 0.10]
    contents: soup
    size: big
  - id: lid-1
    category: lid
    position: [0.00, 0.50, 0.21]
    rests_on: pot-1
  - id: board-1
    category: board
    position: [-0.35, 0.50, 0.01]
    material: wooden
  - id: bread-1
    category: bread
    position: [-0.37, 0.50, 0.06]
    rests_on: board-1
  - id: knife-1
    category: knife
    position: [-0.30, 0.45, 0.025]
    rests_on: board-1
    kind: bread knife
  - id: plate-1
    category: plate
    position: [-0.60, 0.15, 0.02]
    kind: deep
  - id: spoon-1
    category: spoon
    position: [-0.47, 0.15, 0.005]
  - id: plate-2
    category: plate
    position: [-0.20, 0.15, 0.02]
    kind: deep
  - id: spoon-2
    category: spoon
    position: [-0.07, 0.15, 0.005]
  - id: plate-3
    category: plate
    position: [0.20, 0.15, 0.02]
    kind: deep
  - id: spoon-3
    category: spoon
    position: [0.33, 0.15, 0.005]
  - id: plate-4
    category: plate
    position: [0.60, 0.15, 0.02]
    kind: deep
  - id: spoon-4
    category: spoon
    position: [0.73, 0.15, 0.005]
  - id: bottle-1
    category: bottle
    position: [0.40, 0.60, 0.15]
    contents: red wine
    state: open
  - id: glass-1
    category: glass
    position: [0.28, 0.62, 0.07]
  - id: glass-2
    category: glass
    position: [0.52, 0.62, 0.07]
  - id: salt-1
    category: salt shaker
    position: [0.40, 0.75, 0.04]
  - id: pepper-1
    category: pepper shaker
    position: [0.46, 0.75, 0.04]
