name: r6a-containers-bath-stool
batch: "reading-r6a"
style: "containers"
description: >
  Bathroom stool by the bath: my wash bag's open on it with a toothbrush, a little tube of
  toothpaste and a razor inside. A mug holding three make-up brushes. A wicker basket with two
  rolled flannels in it, one blue, one white. A jar of cotton buds, and a bottle of ibuprofen.
requests:
  - text: "the toothpaste"
    targets: [tube-1]
  - text: "a make-up brush"
    targets: [brush-1, brush-2, brush-3]
  - text: "the blue flannel"
    targets: [flannel-1]
  - text: "a flannel"
    targets: [flannel-1, flannel-2]
  - text: "something for my headache"
    targets: [bottle-1]
  - text: "a plaster"
    targets: []
  - text: "my wash bag"
    targets: [washbag-1]
objects:
  - id: washbag-1
    category: wash bag
    position: [-0.12, 0.12, 0.05]
    state: open
  - id: toothbrush-1
    category: toothbrush
    position: [-0.14, 0.12, 0.03]
    in: washbag-1
  - id: tube-1
    category: tube
    position: [-0.1, 0.11, 0.03]
    in: washbag-1
    size: little
    contents: toothpaste
  - id: razor-1
    category: razor
    position: [-0.12, 0.14, 0.03]
    in: washbag-1
  - id: mug-1
    category: mug
    position: [0.12, 0.25, 0.05]
  - id: brush-1
    category: make-up brush
    position: [0.11, 0.25, 0.1]
    in: mug-1
  - id: brush-2
    category: make-up brush
    position: [0.13, 0.25, 0.1]
    in: mug-1
  - id: brush-3
    category: make-up brush
    position: [0.12, 0.26, 0.1]
    in: mug-1
  - id: basket-1
    category: basket
    position: [-0.1, 0.28, 0.06]
    material: wicker
  - id: flannel-1
    category: flannel
    position: [-0.12, 0.28, 0.05]
    in: basket-1
    color: blue
    state: rolled
  - id: flannel-2
    category: flannel
    position: [-0.08, 0.28, 0.05]
    in: basket-1
    color: white
    state: rolled
  - id: jar-1
    category: jar
    position: [0.15, 0.08, 0.04]
    contents: cotton buds
  - id: bottle-1
    category: bottle
    position: [0.05, 0.05, 0.04]
    contents: ibuprofen
