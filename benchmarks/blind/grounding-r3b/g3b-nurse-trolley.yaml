name: "g3b-nurse-trolley"
batch: "grounding-r3b"
description: >
  A nurse's trolley parked beside a hospital bed, stocked for a dressing change
  and the morning medication round.
requests:
  - text: "can you pass me that little cup, the one with her tablets in it"
    kind: "reference"
    targets: ["pillcup"]
  - text: "is there anything sharp on here? I want it well away from the patient"
    kind: "property"
    targets: ["scissors", "syringe"]
    why: "The syringe has a needle, so it counts as sharp along with the scissors."
  - text: "I think he's spiking a fever"
    kind: "need"
    targets: ["thermometer"]
  - text: "something to clean my hands with, quickly"
    kind: "use"
    targets: ["sanitizer"]
  - text: "gauze or tape, whichever's closer to you"
    kind: "alternative"
    targets: ["gauze", "tape"]
  - text: "stethoscope, please?"
    kind: "category"
    targets: []
    why: "There is no stethoscope on the trolley."
objects:
  - id: "gloves"
    category: "box"
    contents: "nitrile gloves"
    position: [-0.35, 0.50, 0.06]
  - id: "sanitizer"
    category: "bottle"
    brand: "purell"
    contents: "hand sanitizer"
    position: [-0.20, 0.55, 0.09]
  - id: "gauze"
    category: "gauze"
    state: "sealed"
    position: [-0.05, 0.30, 0.01]
  - id: "tape"
    category: "medical tape"
    position: [0.05, 0.32, 0.02]
  - id: "scissors"
    category: "scissors"
    position: [0.15, 0.25, 0.01]
  - id: "thermometer"
    category: "thermometer"
    kind: "digital"
    position: [0.28, 0.30, 0.01]
  - id: "bpcuff"
    category: "blood pressure cuff"
    position: [0.30, 0.55, 0.04]
  - id: "syringe"
    category: "syringe"
    state: "sealed"
    position: [0.10, 0.45, 0.01]
  - id: "swabs"
    category: "box"
    contents: "alcohol swabs"
    position: [-0.20, 0.40, 0.03]
  - id: "pillcup"
    category: "cup"
    contents: "tablets"
    material: "plastic"
    size: 1
    position: [-0.30, 0.20, 0.02]
  - id: "watercup"
    category: "cup"
    contents: "water"
    material: "paper"
    size: 2
    position: [-0.20, 0.18, 0.05]
  - id: "kidneydish"
    category: "kidney dish"
    material: "steel"
    position: [0.00, 0.55, 0.02]
