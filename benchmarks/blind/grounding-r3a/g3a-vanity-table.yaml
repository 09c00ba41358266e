name: "g3a-vanity-table"
batch: "grounding-r3a"
description: >
  A bedroom vanity with a red lipstick, a pink lipstick, a Maybelline mascara,
  a bottle of foundation, a makeup brush, a hand mirror, a bottle of Chanel
  perfume, a pack of makeup remover wipes, a hairbrush, a pair of tweezers and
  a bag of cotton pads.
requests:
  - text: "the red lipstick or the pink one, I can't decide"
    kind: "alternative"
    targets: ["lipstick-1", "lipstick-2"]
  - text: "ok I need to take all this makeup off before bed"
    kind: "need"
    targets: ["remover-1"]
  - text: "pass me the Chanel, would you?"
    kind: "brand"
    targets: ["perfume-1"]
  - text: "a lipstick that isn't red"
    kind: "negation"
    targets: ["lipstick-2"]
  - text: "something to tie my hair back with"
    kind: "use"
    targets: []
    why: "there is a hairbrush but no hair tie, clip or band"
  - text: "that thing I used on my eyelashes this morning"
    kind: "reference"
    targets: ["mascara-1"]
objects:
  - id: "lipstick-1"
    category: "lipstick"
    color: "red"
    position: [-0.3, 0.15, 0.02]
  - id: "lipstick-2"
    category: "lipstick"
    color: "pink"
    position: [-0.25, 0.15, 0.02]
  - id: "mascara-1"
    category: "mascara"
    brand: "maybelline"
    position: [-0.15, 0.2, 0.02]
  - id: "foundation-1"
    category: "bottle"
    contents: "foundation"
    position: [-0.05, 0.35, 0.05]
  - id: "brush-1"
    category: "makeup brush"
    position: [0.05, 0.15, 0.01]
  - id: "mirror-1"
    category: "hand mirror"
    position: [0.0, 0.55, 0.01]
  - id: "perfume-1"
    category: "bottle"
    brand: "chanel"
    contents: "perfume"
    position: [0.3, 0.5, 0.06]
  - id: "remover-1"
    category: "makeup remover wipes"
    position: [0.2, 0.25, 0.02]
  - id: "hairbrush-1"
    category: "hairbrush"
    position: [0.45, 0.2, 0.02]
  - id: "tweezers-1"
    category: "tweezers"
    position: [0.15, 0.1, 0.005]
  - id: "pads-1"
    category: "cotton pads"
    position: [-0.4, 0.4, 0.04]
