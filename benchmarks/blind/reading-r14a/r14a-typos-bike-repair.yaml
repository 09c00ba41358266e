name: r14a-typos-bike-repair
batch: "reading-r14a"
style: "typos"
description: >
  Bike stuf on the garage bench: a set of tyre levres (three, yelow plastic),
  a punture repair kit, the track pump standing up at the back, an alen key
  set, and two inner tubes - a new one still in its box and the old one with
  the hole in it. Plus an oily rag and a can of WD40 on the rihgt.
requests:
  - text: a tyre lever
    targets: [lever-1, lever-2, lever-3]
  - text: the new inner tube
    targets: [tube-1]
  - text: an inner tube
    targets: [tube-1, tube-2]
  - text: the pump
    targets: [pump-1]
  - text: the WD-40
    targets: [can-1]
  - text: the puncture kit
    targets: [kit-1]
  - text: a spanner
    targets: []
objects:
  - id: lever-1
    category: tyre lever
    position: [-0.40, 0.20, 0.005]
    color: yellow
    material: plastic
  - id: lever-2
    category: tyre lever
    position: [-0.37, 0.20, 0.005]
    color: yellow
    material: plastic
  - id: lever-3
    category: tyre lever
    position: [-0.34, 0.20, 0.005]
    color: yellow
    material: plastic
  - id: kit-1
    category: puncture repair kit
    position: [-0.20, 0.20, 0.015]
  - id: pump-1
    category: pump
    position: [0.0, 0.65, 0.30]
    kind: track
  - id: keys-1
    category: allen key set
    position: [-0.05, 0.25, 0.01]
  - id: box-1
    category: box
    position: [0.15, 0.35, 0.04]
  - id: tube-1
    category: inner tube
    position: [0.15, 0.35, 0.035]
    in: box-1
    state: new
  - id: tube-2
    category: inner tube
    position: [0.15, 0.15, 0.02]
    state: old
    damage: hole
  - id: rag-1
    category: rag
    position: [0.35, 0.20, 0.01]
    state: oily
  - id: can-1
    category: can
    position: [0.45, 0.30, 0.09]
    brand: wd-40
