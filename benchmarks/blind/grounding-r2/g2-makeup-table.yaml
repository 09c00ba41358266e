name: "g2-makeup-table"
batch: "grounding-r2"
description: "A make-up table with a mirror at the back. There's a red Maybelline lipstick, a nude MAC lipstick, a black mascara, a compact of pressed powder, a bottle of liquid foundation, and a cup holding a big fluffy powder brush and a small eyeshadow brush. Also an eyelash curler, a pack of makeup wipes, a bottle of Garnier micellar water and a bottle of coral nail polish."
requests:
  - text: "I need to take my make-up off"
    kind: "need"
    targets: ["wipes-1", "micellar-1"]
  - text: "a lipstick that isn't red"
    kind: "negation"
    targets: ["lip-nude"]
  - text: "grab me the Maybelline"
    kind: "brand"
    targets: ["lip-red"]
  - text: "the little brush, not the big fluffy one"
    kind: "combined"
    targets: ["brush-2"]
  - text: "hand me a lipstick"
    kind: "category"
    targets: ["lip-red", "lip-nude"]
objects:
  - id: "mirror-1"
    category: "mirror"
    position: [0.0, 0.7, 0.2]
  - id: "lip-red"
    category: "lipstick"
    position: [-0.4, 0.25, 0.04]
    brand: "maybelline"
    color: "red"
  - id: "lip-nude"
    category: "lipstick"
    position: [-0.32, 0.25, 0.04]
    brand: "mac"
    color: "nude"
  - id: "mascara-1"
    category: "mascara"
    position: [-0.22, 0.25, 0.05]
    color: "black"
  - id: "compact-1"
    category: "compact"
    position: [-0.08, 0.25, 0.01]
    contents: "pressed powder"
  - id: "found-1"
    category: "bottle"
    position: [0.05, 0.38, 0.06]
    contents: "foundation"
    kind: "liquid"
  - id: "cup-1"
    category: "cup"
    position: [0.2, 0.45, 0.06]
  - id: "brush-1"
    category: "brush"
    position: [0.19, 0.45, 0.12]
    in: "cup-1"
    kind: "powder"
    size: 2
  - id: "brush-2"
    category: "brush"
    position: [0.21, 0.45, 0.1]
    in: "cup-1"
    kind: "eyeshadow"
    size: 1
  - id: "curler-1"
    category: "eyelash curler"
    position: [0.1, 0.15, 0.01]
  - id: "wipes-1"
    category: "pack"
    position: [0.33, 0.22, 0.02]
    contents: "makeup wipes"
  - id: "micellar-1"
    category: "bottle"
    position: [0.45, 0.4, 0.1]
    brand: "garnier"
    contents: "micellar water"
  - id: "polish-1"
    category: "bottle"
    position: [0.47, 0.15, 0.03]
    contents: "nail polish"
    color: "coral"
