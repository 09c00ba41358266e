name: "g2-bathroom-medicine-cabinet"
batch: "grounding-r2"
description: "The bathroom cabinet got emptied out onto the counter: pink Pepto-Bismol, a bottle of Tums, green NyQuil, a tube of Orajel, contact lens solution, a contact lens case, a box of Q-tips, a nail clipper, a bottle of aspirin, and an empty pill bottle."
requests:
  - text: "my stomach is killing me, awful heartburn"
    kind: "need"
    targets: ["tums-1", "pepto-1"]
  - text: "I've got a toothache"
    kind: "need"
    targets: ["orajel-1", "aspirin-1"]
    why: "aspirin eases the pain; Orajel numbs the tooth"
  - text: "something to trim my nails"
    kind: "use"
    targets: ["clipper-1"]
  - text: "would you mind grabbing the NyQuil?"
    kind: "brand"
    targets: ["nyquil-1"]
  - text: "anything pink?"
    kind: "property"
    targets: ["pepto-1"]
  - text: "that bottle's empty, give it here so I can toss it"
    kind: "reference"
    targets: ["pill-empty"]
objects:
  - id: "pepto-1"
    category: "bottle"
    position: [-0.45, 0.42, 0.1]
    brand: "pepto-bismol"
    color: "pink"
  - id: "tums-1"
    category: "bottle"
    position: [-0.3, 0.42, 0.06]
    brand: "tums"
  - id: "nyquil-1"
    category: "bottle"
    position: [-0.15, 0.42, 0.1]
    brand: "nyquil"
    color: "green"
  - id: "orajel-1"
    category: "tube"
    position: [0.0, 0.25, 0.01]
    brand: "orajel"
  - id: "solution-1"
    category: "bottle"
    position: [0.05, 0.45, 0.09]
    contents: "contact lens solution"
  - id: "lenscase-1"
    category: "contact lens case"
    position: [0.18, 0.25, 0.01]
  - id: "qtips-1"
    category: "box"
    position: [0.3, 0.45, 0.04]
    brand: "q-tips"
    contents: "cotton swabs"
  - id: "clipper-1"
    category: "nail clipper"
    position: [0.4, 0.25, 0.005]
  - id: "aspirin-1"
    category: "bottle"
    position: [-0.25, 0.2, 0.05]
    contents: "aspirin"
  - id: "pill-empty"
    category: "bottle"
    position: [-0.12, 0.2, 0.05]
    state: "empty"
    kind: "pill"
