name: r13b-non-native-workshop
batch: "reading-r13b"
style: "non-native"
description: >
  This is workbench of my father. Under there is many tools, but I tell you only
  what is on the top. Drill is on left side, colour yellow. Next to drill are lying
  two screwdriver, the one with red handle is flat and other one is cross. In the
  middle there is box from metal, open, with nails inside. On right side is the
  level, the long one, and on the level somebody has put a pencil. In front of
  everything is pair of gloves, very dirty.
requests:
  - text: the flat screwdriver
    targets: [sd-1]
  - text: a screwdriver
    targets: [sd-1, sd-2]
  - text: I need the nails
    targets: [box-1]
  - text: give me the level
    targets: [level-1]
  - text: the pencil
    targets: [pencil-1]
  - text: the drill
    targets: [drill-1]
  - text: pass me a hammer
    targets: []
objects:
  - id: drill-1
    category: drill
    position: [-0.45, 0.40, 0.08]
    color: yellow
  - id: sd-1
    category: screwdriver
    position: [-0.25, 0.35, 0.015]
    handle: red
    kind: flat
  - id: sd-2
    category: screwdriver
    position: [-0.22, 0.42, 0.015]
    kind: cross
  - id: box-1
    category: box
    position: [0.00, 0.45, 0.04]
    material: metal
    state: open
    contents: nails
  - id: level-1
    category: level
    position: [0.40, 0.45, 0.03]
    length: long
  - id: pencil-1
    category: pencil
    position: [0.40, 0.45, 0.065]
    rests_on: level-1
  - id: gloves-1
    category: gloves
    position: [0.00, 0.12, 0.01]
    state: dirty
