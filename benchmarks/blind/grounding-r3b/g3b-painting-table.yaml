name: "g3b-painting-table"
batch: "grounding-r3b"
description: >
  An acrylic painting table next to an easel, with tubes of paint, two brushes,
  a jar of murky rinse water and a used rag.
requests:
  - text: "the thinner brush, the little one"
    kind: "property"
    targets: ["brushsmall"]
  - text: "that dirty jar, could you dump it and get me fresh water"
    kind: "reference"
    targets: ["jar"]
  - text: "a paint, any paint"
    kind: "category"
    targets: ["paintblue", "paintred", "paintwhite"]
  - text: "any colour but white"
    kind: "negation"
    targets: ["paintblue", "paintred"]
  - text: "something to wipe my brush on"
    kind: "use"
    targets: ["rag"]
  - text: "a tube of paint in a cool colour"
    kind: "combined"
    targets: ["paintblue"]
objects:
  - id: "paintblue"
    category: "tube"
    brand: "winsor & newton"
    contents: "acrylic paint"
    color: "blue"
    position: [-0.30, 0.30, 0.02]
  - id: "paintred"
    category: "tube"
    brand: "winsor & newton"
    contents: "acrylic paint"
    color: "red"
    position: [-0.22, 0.32, 0.02]
  - id: "paintwhite"
    category: "tube"
    brand: "winsor & newton"
    contents: "acrylic paint"
    color: "white"
    position: [-0.14, 0.30, 0.02]
  - id: "jar"
    category: "jar"
    contents: "water"
    state: "dirty"
    position: [0.30, 0.50, 0.06]
  - id: "brushbig"
    category: "brush"
    size: 2
    position: [0.05, 0.20, 0.01]
  - id: "brushsmall"
    category: "brush"
    size: 1
    position: [0.12, 0.20, 0.01]
  - id: "palette"
    category: "palette"
    position: [0.00, 0.40, 0.01]
  - id: "rag"
    category: "rag"
    state: "used"
    position: [0.35, 0.25, 0.01]
  - id: "maskingtape"
    category: "masking tape"
    position: [-0.35, 0.55, 0.02]
  - id: "paletteknife"
    category: "palette knife"
    rests_on: "palette"
    position: [0.02, 0.42, 0.02]
  - id: "sketchbook"
    category: "sketchbook"
    position: [-0.10, 0.60, 0.01]
  - id: "pencil"
    category: "pencil"
    position: [-0.05, 0.15, 0.005]
