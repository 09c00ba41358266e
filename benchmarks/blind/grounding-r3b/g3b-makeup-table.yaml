name: "g3b-makeup-table"
batch: "grounding-r3b"
description: >
  A makeup table in front of a mirror, set up for getting ready for a wedding,
  with products and tools laid out.
requests:
  - text: "a lipstick that's not red, something more natural"
    kind: "combined"
    targets: ["lipnude"]
  - text: "something to take my makeup off"
    kind: "use"
    targets: ["micellar", "cottonpads"]
  - text: "that pink egg-shaped one, pass it"
    kind: "reference"
    targets: ["sponge"]
  - text: "hand me the Maybelline"
    kind: "brand"
    targets: ["mascara"]
  - text: "ugh, there's a stray hair in my eyebrow"
    kind: "need"
    targets: ["tweezers"]
  - text: "the brush or the sponge, whichever"
    kind: "alternative"
    targets: ["brush", "sponge"]
objects:
  - id: "lipred"
    category: "lipstick"
    color: "red"
    position: [-0.30, 0.25, 0.02]
  - id: "lipnude"
    category: "lipstick"
    color: "nude"
    position: [-0.25, 0.23, 0.02]
  - id: "mascara"
    category: "tube"
    brand: "maybelline"
    contents: "mascara"
    position: [-0.15, 0.30, 0.02]
  - id: "foundation"
    category: "bottle"
    contents: "foundation"
    position: [-0.05, 0.45, 0.06]
  - id: "brush"
    category: "makeup brush"
    position: [0.05, 0.25, 0.01]
  - id: "sponge"
    category: "makeup sponge"
    color: "pink"
    shape: "egg"
    position: [0.12, 0.28, 0.03]
  - id: "cottonpads"
    category: "bag"
    contents: "cotton pads"
    position: [0.25, 0.50, 0.04]
  - id: "micellar"
    category: "bottle"
    brand: "garnier"
    contents: "micellar water"
    position: [0.35, 0.55, 0.10]
  - id: "mirror"
    category: "hand mirror"
    position: [0.00, 0.60, 0.01]
  - id: "tweezers"
    category: "tweezers"
    position: [0.20, 0.18, 0.005]
  - id: "curler"
    category: "eyelash curler"
    position: [0.30, 0.25, 0.01]
  - id: "compact"
    category: "compact"
    contents: "pressed powder"
    position: [-0.35, 0.50, 0.01]
