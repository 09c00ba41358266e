name: r14b-typos-office
batch: "reading-r14b"
style: "typos"
description: >-
  desk: my laptop (closed), a stak of three folders, blue on the botom then
  yelow then red on top, a stapeler, a box of paperclips and my phone face
  down. Theres also a litle cactus in the back rigth corner and two pencils,
  one sharpend and one broken.
requests:
  - text: the blue foler
    targets: [folder-1]
  - text: a folder
    targets: [folder-1, folder-2, folder-3]
  - text: a sharpened pencil
    targets: [pencil-1]
  - text: paperclips
    targets: [box-1]
  - text: the cactus
    targets: [cactus-1]
  - text: my charger
    targets: []
objects:
  - id: laptop-1
    category: laptop
    position: [0.00, 0.40, 0.01]
    state: closed
  - id: folder-1
    category: folder
    position: [-0.35, 0.30, 0.005]
    color: blue
  - id: folder-2
    category: folder
    position: [-0.35, 0.30, 0.015]
    rests_on: folder-1
    color: yellow
  - id: folder-3
    category: folder
    position: [-0.35, 0.30, 0.025]
    rests_on: folder-2
    color: red
  - id: stapler-1
    category: stapler
    position: [-0.20, 0.55, 0.03]
  - id: box-1
    category: box
    position: [-0.10, 0.60, 0.02]
    contents: paperclips
  - id: phone-1
    category: phone
    position: [0.25, 0.20, 0.005]
    state: face down
  - id: cactus-1
    category: cactus
    position: [0.45, 0.70, 0.06]
    size: little
  - id: pencil-1
    category: pencil
    position: [0.15, 0.15, 0.005]
    state: sharpened
  - id: pencil-2
    category: pencil
    position: [0.20, 0.12, 0.005]
    state: broken
