name: r11a-non-native-kitchen
batch: "reading-r11a"
style: "non-native"
description: >
  Kitchen table after I was cooking. The pot with soup is in the middle, it has the lid
  on it. Also there is three onions, two red and one white, the white is cut in half but
  I count him like one. Knife big for the meat is lying on board of wood. Next of the
  board I let the bottle of oil and salt in small bowl. The spoon for tasting is inside
  of the pot, under the lid.
requests:
  - text: "the white onion"
    targets: [onion-3]
  - text: "a red onion"
    targets: [onion-1, onion-2]
  - text: "an onion"
    targets: [onion-1, onion-2, onion-3]
  - text: "the tasting spoon"
    targets: [spoon-1]
  - text: "the salt"
    targets: [bowl-1]
  - text: "the big knife"
    targets: [knife-1]
  - text: "the wooden board"
    targets: [board-1]
objects:
  - id: pot-1
    category: pot
    position: [0.0, 0.45, 0.08]
    contents: soup
  - id: lid-1
    category: lid
    position: [0.0, 0.45, 0.165]
    rests_on: pot-1
  - id: spoon-1
    category: spoon
    position: [0.02, 0.45, 0.1]
    in: pot-1
    kind: tasting
  - id: onion-1
    category: onion
    position: [0.3, 0.55, 0.04]
    color: red
  - id: onion-2
    category: onion
    position: [0.37, 0.58, 0.04]
    color: red
  - id: onion-3
    category: onion
    position: [0.33, 0.45, 0.03]
    color: white
    state: cut in half
  - id: board-1
    category: board
    position: [-0.3, 0.25, 0.01]
    material: wood
  - id: knife-1
    category: knife
    position: [-0.3, 0.25, 0.025]
    rests_on: board-1
    kind: meat
    size: big
  - id: bottle-1
    category: bottle
    position: [-0.5, 0.4, 0.12]
    contents: oil
  - id: bowl-1
    category: bowl
    position: [-0.45, 0.15, 0.025]
    size: small
    contents: salt
