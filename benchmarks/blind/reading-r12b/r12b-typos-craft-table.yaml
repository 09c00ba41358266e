name: r12b-typos-craft-table
batch: "reading-r12b"
style: "typos"
description: >
  Craft tabel after the kids finnished: three paint brushs, a red one, a blue one
  and a yelow one. The palete with paint all over it. A jar of water thats gone
  realy muddy. Scisors, the glue gun (its unpluged dont worry), a roll of washi
  tape, and a coupel of pencils, one just sharpend.
requests:
  - text: the yelow brush
    targets: [brush-3]
  - text: a paintbrush
    targets: [brush-1, brush-2, brush-3]
  - text: the sharp pencil
    targets: [pencil-1]
  - text: hand me the glue gun
    targets: [gun-1]
  - text: the washi tape
    targets: [tape-1]
  - text: the jar of water
    targets: [jar-1]
objects:
  - id: brush-1
    category: paintbrush
    position: [-0.4, 0.25, 0.01]
    color: red
  - id: brush-2
    category: paintbrush
    position: [-0.36, 0.27, 0.01]
    color: blue
  - id: brush-3
    category: paintbrush
    position: [-0.32, 0.29, 0.01]
    color: yellow
  - id: palette-1
    category: palette
    position: [-0.1, 0.45, 0.01]
  - id: jar-1
    category: jar
    position: [-0.35, 0.55, 0.06]
    contents: water
    state: muddy
  - id: scissors-1
    category: scissors
    position: [0.15, 0.2, 0.01]
  - id: gun-1
    category: glue gun
    position: [0.35, 0.45, 0.05]
    state: unplugged
  - id: tape-1
    category: tape
    position: [0.2, 0.6, 0.02]
    kind: washi
  - id: pencil-1
    category: pencil
    position: [0.4, 0.15, 0.005]
    state: sharpened
  - id: pencil-2
    category: pencil
    position: [0.45, 0.18, 0.005]
