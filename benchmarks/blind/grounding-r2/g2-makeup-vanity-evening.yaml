name: "g2-makeup-vanity-evening"
batch: "grounding-r2"
description: "An evening vanity: a round mirror, a bottle of Chanel No. 5 perfume, a small bottle of Jo Malone cologne, a gold eyeshadow palette, a black eyeliner pencil, a brown eyebrow pencil, tweezers, a can of Elnett hairspray, a velvet jewellery box, and a glass of white wine."
requests:
  - text: "hand me a fragrance"
    kind: "category"
    targets: ["chanel-1", "jomalone-1"]
  - text: "um, the Chanel, please"
    kind: "brand"
    targets: ["chanel-1"]
  - text: "the brown pencil"
    kind: "combined"
    targets: ["brow-1"]
  - text: "my hair keeps falling out of place"
    kind: "need"
    targets: ["elnett-1"]
  - text: "a red lipstick"
    kind: "combined"
    targets: []
    why: "there is no lipstick on this vanity"
objects:
  - id: "chanel-1"
    category: "bottle"
    position: [-0.45, 0.4, 0.07]
    brand: "chanel"
    contents: "perfume"
  - id: "jomalone-1"
    category: "bottle"
    position: [-0.32, 0.4, 0.06]
    brand: "jo malone"
    contents: "cologne"
    size: 1
  - id: "wine-1"
    category: "glass"
    position: [-0.3, 0.18, 0.08]
    contents: "white wine"
  - id: "palette-1"
    category: "eyeshadow palette"
    position: [-0.15, 0.25, 0.01]
    color: "gold"
  - id: "liner-1"
    category: "eyeliner"
    position: [0.0, 0.22, 0.005]
    color: "black"
    kind: "pencil"
  - id: "brow-1"
    category: "eyebrow pencil"
    position: [0.07, 0.22, 0.005]
    color: "brown"
  - id: "tweezers-1"
    category: "tweezers"
    position: [0.15, 0.22, 0.005]
  - id: "mirror-1"
    category: "mirror"
    position: [0.0, 0.58, 0.1]
    shape: "round"
  - id: "elnett-1"
    category: "can"
    position: [0.3, 0.45, 0.1]
    brand: "elnett"
    contents: "hairspray"
  - id: "jbox-1"
    category: "jewellery box"
    position: [0.4, 0.22, 0.04]
    material: "velvet"
