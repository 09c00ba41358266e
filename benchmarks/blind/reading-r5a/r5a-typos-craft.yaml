name: r5a-typos-craft
batch: "reading-r5a"
style: "typos"
description: >
  Craft tabel after the kids are done with it: a glue stik with the lid
  missing, a tub of glitter, scisors with pink handels, three paintbrushs
  standing in a jar of water (one thin one, two fat ones), a green ball of wool
  and a yelow one, and a ruller.
requests:
  - text: the thin brush
    targets: [brush-1]
  - text: a paintbrush
    targets: [brush-1, brush-2, brush-3]
  - text: the glitter
    targets: [tub-1]
  - text: the green wool
    targets: [wool-1]
  - text: the glue
    targets: [glue-1]
  - text: the scissors
    targets: [scissors-1]
  - text: one of the fat brushes
    targets: [brush-2, brush-3]
objects:
  - {id: glue-1, category: glue stick, position: [-0.40, 0.20, 0.02], state: lid missing}
  - {id: tub-1, category: tub, position: [-0.20, 0.40, 0.04], contents: glitter}
  - {id: scissors-1, category: scissors, position: [0.00, 0.12, 0.005], color: pink}
  - {id: jar-1, category: jar, position: [0.25, 0.45, 0.06], contents: water}
  - {id: brush-1, category: paintbrush, position: [0.24, 0.45, 0.12], in: jar-1, size: 1}
  - {id: brush-2, category: paintbrush, position: [0.26, 0.45, 0.12], in: jar-1, size: 2}
  - {id: brush-3, category: paintbrush, position: [0.25, 0.47, 0.12], in: jar-1, size: 2}
  - {id: wool-1, category: ball of wool, position: [0.45, 0.20, 0.04], color: green}
  - {id: wool-2, category: ball of wool, position: [0.45, 0.32, 0.04], color: yellow}
  - {id: ruler-1, category: ruler, position: [-0.10, 0.60, 0.002]}
