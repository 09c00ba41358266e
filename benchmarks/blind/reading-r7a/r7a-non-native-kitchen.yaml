name: r7a-non-native-kitchen
batch: "reading-r7a"
style: "non-native"
description: >
  In kitchen on the table I have prepare everything for cooking.
  There is one pot with cover, inside are potatoes, four.
  Beside of pot is the onions, two, one red and one is white.
  Also knife big and small knife, the small is more sharp.
  Cutting board is from wood. And bottle of olive oil, is almost finish.
requests:
  - text: give me one potato
    targets: [potato-1, potato-2, potato-3, potato-4]
  - text: the red onion
    targets: [onion-1]
  - text: pass me the sharper knife
    targets: [knife-2]
  - text: an onion
    targets: [onion-1, onion-2]
  - text: the oil
    targets: [bottle-1]
  - text: take the lid
    targets: [lid-1]
objects:
  - id: pot-1
    category: pot
    position: [-0.25, 0.45, 0.08]
  - id: lid-1
    category: lid
    position: [-0.25, 0.45, 0.17]
    rests_on: pot-1
  - id: potato-1
    category: potato
    position: [-0.28, 0.43, 0.04]
    in: pot-1
  - id: potato-2
    category: potato
    position: [-0.22, 0.43, 0.04]
    in: pot-1
  - id: potato-3
    category: potato
    position: [-0.28, 0.48, 0.04]
    in: pot-1
  - id: potato-4
    category: potato
    position: [-0.22, 0.48, 0.08]
    in: pot-1
  - id: onion-1
    category: onion
    color: red
    position: [-0.05, 0.45, 0.04]
  - id: onion-2
    category: onion
    color: white
    position: [0.02, 0.47, 0.04]
  - id: knife-1
    category: knife
    size: 2
    sharpness: 1
    position: [0.30, 0.15, 0.01]
  - id: knife-2
    category: knife
    size: 1
    sharpness: 2
    position: [0.30, 0.25, 0.01]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.10, 0.20, 0.01]
  - id: bottle-1
    category: bottle
    contents: olive oil
    state: almost finished
    position: [0.45, 0.60, 0.12]
