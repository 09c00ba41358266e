name: "g3b-florist-bench"
batch: "grounding-r3b"
description: >
  A florist's work bench in the back of the shop, with fresh bunches waiting to
  be made into bouquets and the usual wrapping supplies.
requests:
  - text: "some flowers for the front window"
    kind: "category"
    targets: ["roses", "tulips", "sunflowers"]
    why: "Eucalyptus is foliage, not flowers."
  - text: "yellow flowers, but not the big ones"
    kind: "combined"
    targets: ["tulips"]
  - text: "somehting to cut these stems with"
    kind: "use"
    targets: ["secateurs"]
  - text: "is anything on here breakable? move it before it gets knocked"
    kind: "property"
    targets: ["vase"]
  - text: "those red ones I put aside for Mrs Chen"
    kind: "reference"
    targets: ["roses"]
  - text: "ribbon or string, to tie it off"
    kind: "alternative"
    targets: ["ribbon", "twine"]
objects:
  - id: "roses"
    category: "bunch"
    kind: "roses"
    color: "red"
    position: [-0.35, 0.45, 0.04]
  - id: "tulips"
    category: "bunch"
    kind: "tulips"
    color: "yellow"
    size: 1
    position: [-0.15, 0.50, 0.04]
  - id: "sunflowers"
    category: "bunch"
    kind: "sunflowers"
    color: "yellow"
    size: 2
    position: [0.05, 0.55, 0.06]
  - id: "eucalyptus"
    category: "bunch"
    kind: "eucalyptus"
    color: "silver-green"
    position: [0.25, 0.50, 0.04]
  - id: "secateurs"
    category: "secateurs"
    position: [0.00, 0.20, 0.01]
  - id: "ribbon"
    category: "ribbon"
    color: "pink"
    position: [0.20, 0.20, 0.02]
  - id: "kraftpaper"
    category: "roll"
    contents: "kraft paper"
    position: [-0.35, 0.20, 0.05]
  - id: "vase"
    category: "vase"
    material: "glass"
    state: "empty"
    position: [0.40, 0.35, 0.12]
  - id: "wateringcan"
    category: "watering can"
    position: [0.40, 0.60, 0.12]
  - id: "floraltape"
    category: "floral tape"
    position: [0.10, 0.30, 0.01]
  - id: "card"
    category: "gift card"
    position: [-0.10, 0.18, 0.005]
  - id: "twine"
    category: "twine"
    position: [0.28, 0.22, 0.02]
