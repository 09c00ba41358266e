name: r9b-non-native-bathroom
batch: "reading-r9b"
style: "non-native"
description: >
  In bathroom on the shelf near sink there is: shampoo bottle big and conditioner bottle small,
  both are green. One hairbrush black. Cotton pads in a glass jar with lid of metal. Also the
  nail clipper, very small, it is front.
requests:
  - text: the shampoo
    targets: [bottle-1]
  - text: the smaller bottle
    targets: [bottle-2]
  - text: a green bottle
    targets: [bottle-1, bottle-2]
  - text: the nail clippers
    targets: [clipper-1]
  - text: cotton pads
    targets: [pad-1]
objects:
  - {id: bottle-1, category: bottle, contents: shampoo, color: green, size: 2, position: [-0.2, 0.25, 0.1]}
  - {id: bottle-2, category: bottle, contents: conditioner, color: green, size: 1, position: [-0.08, 0.25, 0.07]}
  - {id: brush-1, category: hairbrush, color: black, position: [0.15, 0.25, 0.02]}
  - {id: jar-1, category: jar, material: glass, position: [0.3, 0.3, 0.06]}
  - {id: pad-1, category: cotton pads, in: jar-1, position: [0.3, 0.3, 0.05]}
  - {id: lid-1, category: lid, material: metal, rests_on: jar-1, position: [0.3, 0.3, 0.12]}
  - {id: clipper-1, category: nail clipper, position: [0.05, 0.05, 0.01]}
