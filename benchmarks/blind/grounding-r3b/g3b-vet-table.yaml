name: "g3b-vet-table"
batch: "grounding-r3b"
description: >
  A vet's examination table, cleared for a dog's post-surgery check-up, with
  instruments and supplies along the side.
requests:
  - text: "he just won't stop licking his stitches"
    kind: "need"
    targets: ["cone"]
  - text: "something to trim his claws with"
    kind: "use"
    targets: ["clippers"]
  - text: "a treat for the good boy?"
    kind: "category"
    targets: ["treats"]
  - text: "a leash, not the red one"
    kind: "negation"
    targets: ["leashblue"]
  - text: "the one I just used on him, it needs wiping down"
    kind: "reference"
    targets: ["thermometer"]
  - text: "do we have any Frontline for him?"
    kind: "brand"
    targets: []
    why: "There is no Frontline flea treatment on the table."
objects:
  - id: "treats"
    category: "jar"
    contents: "dog treats"
    position: [-0.40, 0.55, 0.08]
  - id: "stethoscope"
    category: "stethoscope"
    position: [-0.25, 0.30, 0.01]
  - id: "muzzle"
    category: "muzzle"
    position: [-0.15, 0.50, 0.03]
  - id: "clippers"
    category: "nail clippers"
    position: [0.00, 0.20, 0.01]
  - id: "leashred"
    category: "leash"
    color: "red"
    position: [0.30, 0.60, 0.01]
  - id: "leashblue"
    category: "leash"
    color: "blue"
    position: [0.38, 0.50, 0.01]
  - id: "cone"
    category: "cone collar"
    position: [0.25, 0.35, 0.08]
  - id: "syringe"
    category: "syringe"
    position: [0.10, 0.25, 0.01]
  - id: "thermometer"
    category: "thermometer"
    state: "used"
    position: [-0.10, 0.18, 0.01]
  - id: "brush"
    category: "brush"
    position: [0.15, 0.55, 0.02]
  - id: "ointment"
    category: "tube"
    contents: "ointment"
    position: [-0.30, 0.20, 0.01]
  - id: "cotton"
    category: "bag"
    contents: "cotton balls"
    position: [0.00, 0.55, 0.04]
