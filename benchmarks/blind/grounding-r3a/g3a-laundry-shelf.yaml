name: "g3a-laundry-shelf"
batch: "grounding-r3a"
description: >
  A laundry-room shelf with a jug of Tide detergent, a jug of Clorox bleach, a
  blue spray bottle of Windex, a yellow sponge, pink rubber gloves, a box of
  Bounce dryer sheets, a Tide to Go stain pen, a scrub brush, a rag and a
  canister of Lysol disinfecting wipes.
requests:
  - text: "could I have that blue spray I used on the mirror yesterday?"
    kind: "reference"
    targets: ["windex-1"]
  - text: "I need something to disinfect the kitchen counter"
    kind: "use"
    targets: ["lysol-1", "bleach-1"]
  - text: "not the Tide jug, the other one"
    kind: "negation"
    targets: ["bleach-1"]
  - text: "toss me the bounce"
    kind: "brand"
    targets: ["bounce-1"]
  - text: "anything pink up there?"
    kind: "property"
    targets: ["gloves-1"]
  - text: "the Tide pen or the bleach, whichever's handy"
    kind: "alternative"
    targets: ["stainpen-1", "bleach-1"]
objects:
  - id: "tide-1"
    category: "jug"
    brand: "tide"
    contents: "laundry detergent"
    position: [-0.45, 0.45, 0.15]
  - id: "bleach-1"
    category: "jug"
    brand: "clorox"
    contents: "bleach"
    position: [-0.3, 0.45, 0.15]
  - id: "windex-1"
    category: "spray bottle"
    brand: "windex"
    contents: "glass cleaner"
    color: "blue"
    position: [-0.12, 0.4, 0.12]
  - id: "sponge-1"
    category: "sponge"
    color: "yellow"
    position: [0.0, 0.15, 0.02]
  - id: "gloves-1"
    category: "rubber gloves"
    color: "pink"
    position: [0.12, 0.2, 0.01]
  - id: "bounce-1"
    category: "box"
    brand: "bounce"
    contents: "dryer sheets"
    position: [0.25, 0.45, 0.07]
  - id: "stainpen-1"
    category: "stain pen"
    brand: "tide to go"
    position: [0.3, 0.15, 0.01]
  - id: "brush-1"
    category: "scrub brush"
    position: [0.42, 0.2, 0.03]
  - id: "rag-1"
    category: "rag"
    position: [-0.3, 0.15, 0.01]
  - id: "lysol-1"
    category: "canister"
    brand: "lysol"
    contents: "disinfecting wipes"
    position: [0.45, 0.5, 0.1]
