name: r8b-containers-bathroom
batch: "reading-r8b"
style: "containers"
description: >
  The little table by the bath: a cup with two toothbrushes and a tube of
  toothpaste standing in it. My washbag is unzipped, and inside it there's a
  razor, a bottle of shampoo and a tiny travel tube of sunscreen. A box of
  tissues at the back. The soap dish has a bar of lavender soap on it, and
  there's a pot of cotton wool with its lid resting on top, not screwed on.
requests:
  - text: a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: the toothpaste
    targets: [tube-1]
  - text: the sunscreen
    targets: [tube-2]
  - text: pass me a tube
    targets: [tube-1, tube-2]
  - text: some cotton wool
    targets: [pot-1]
  - text: tissues
    targets: [box-1]
  - text: the hairbrush
    targets: []
objects:
  - id: cup-1
    category: cup
    position: [-0.3, 0.25, 0.05]
  - id: toothbrush-1
    category: toothbrush
    in: cup-1
    position: [-0.31, 0.25, 0.1]
  - id: toothbrush-2
    category: toothbrush
    in: cup-1
    position: [-0.29, 0.25, 0.1]
  - id: tube-1
    category: tube
    contents: toothpaste
    in: cup-1
    position: [-0.3, 0.26, 0.09]
  - id: washbag-1
    category: washbag
    state: unzipped
    position: [0.1, 0.25, 0.06]
  - id: razor-1
    category: razor
    in: washbag-1
    position: [0.06, 0.25, 0.03]
  - id: bottle-1
    category: bottle
    contents: shampoo
    in: washbag-1
    position: [0.11, 0.25, 0.05]
  - id: tube-2
    category: tube
    contents: sunscreen
    size: tiny
    kind: travel
    in: washbag-1
    position: [0.15, 0.24, 0.02]
  - id: box-1
    category: box
    contents: tissues
    position: [0.0, 0.6, 0.06]
  - id: soap-dish-1
    category: soap dish
    position: [0.35, 0.4, 0.01]
  - id: soap-1
    category: soap
    scent: lavender
    rests_on: soap-dish-1
    position: [0.35, 0.4, 0.03]
  - id: pot-1
    category: pot
    contents: cotton wool
    position: [-0.35, 0.55, 0.05]
  - id: lid-1
    category: lid
    rests_on: pot-1
    position: [-0.35, 0.55, 0.105]
