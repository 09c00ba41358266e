name: "r3b-non-native-florist"
style: "non-native"
batch: "reading-r3b"
description: >
  In the table of my flower shop is three vase. The big one have red roses,
  it is in the middle. The small one, at left, have white tulips, and the
  other one, the medium, at right, is empty, no flowers. Also there is a
  scissor for cut the stems in front, and a roll of ribbon pink. The bucket
  with water is under the table, not on it.
requests:
  - text: "give me the vase with the tulips"
    targets: ["vase-1"]
  - text: "the empty vase please"
    targets: ["vase-3"]
  - text: "the most big vase"
    targets: ["vase-2"]
  - text: "the ribbon"
    targets: ["roll-1"]
  - text: "the scissor"
    targets: ["scissors-1"]
objects:
  - id: "vase-1"
    category: "vase"
    position: [-0.3, 0.45, 0.1]
    size: 1
    contents: "white tulips"
  - id: "vase-2"
    category: "vase"
    position: [0.0, 0.45, 0.15]
    size: 3
    contents: "red roses"
  - id: "vase-3"
    category: "vase"
    position: [0.3, 0.45, 0.12]
    size: 2
    state: "empty"
  - id: "scissors-1"
    category: "scissors"
    position: [-0.1, 0.15, 0.005]
  - id: "roll-1"
    category: "roll"
    position: [0.25, 0.15, 0.02]
    contents: "ribbon"
    color: "pink"
