name: "g2-camping-table"
batch: "grounding-r2"
description: "Folding table at the campsite. A camp stove with a dented metal kettle of hot water sitting on it; two enamel mugs, one with instant coffee in it and one empty; a box of matches; a can of OFF! bug spray; a bag of marshmallows; a roll of paper towels; a Maglite flashlight; a Swiss Army knife; and a rolled-up wool blanket at the back."
requests:
  - text: "brr, I'm freezing out here"
    kind: "need"
    targets: ["blanket-1"]
    why: "the hot water is in a kettle on the stove; the blanket is what you'd hand someone"
  - text: "something to light the stove"
    kind: "use"
    targets: ["matches-1"]
  - text: "the mosquitoes are eating me alive"
    kind: "need"
    targets: ["off-1"]
  - text: "the flashlight or the knife, whichever's closer"
    kind: "alternative"
    targets: ["flash-1", "sak-1"]
  - text: "can you give me the one that's sitting on the stove?"
    kind: "reference"
    targets: ["kettle-1"]
objects:
  - id: "stove-1"
    category: "stove"
    position: [-0.4, 0.45, 0.08]
    kind: "camp"
  - id: "kettle-1"
    category: "kettle"
    position: [-0.4, 0.45, 0.22]
    rests_on: "stove-1"
    material: "metal"
    state: "dented"
    contents: "water"
    temperature: "hot"
  - id: "mug-1"
    category: "mug"
    position: [-0.15, 0.25, 0.05]
    material: "enamel"
    contents: "coffee"
  - id: "mug-2"
    category: "mug"
    position: [-0.03, 0.25, 0.05]
    material: "enamel"
    state: "empty"
  - id: "matches-1"
    category: "box"
    position: [0.1, 0.18, 0.01]
    contents: "matches"
  - id: "off-1"
    category: "can"
    position: [0.2, 0.45, 0.09]
    brand: "off!"
    contents: "bug spray"
  - id: "flash-1"
    category: "flashlight"
    position: [0.33, 0.25, 0.02]
    brand: "maglite"
  - id: "sak-1"
    category: "knife"
    position: [0.45, 0.2, 0.01]
    brand: "swiss army"
    kind: "pocket"
  - id: "mallow-1"
    category: "bag"
    position: [0.0, 0.5, 0.06]
    contents: "marshmallows"
  - id: "towels-1"
    category: "paper towel"
    position: [0.38, 0.5, 0.12]
    kind: "roll"
  - id: "blanket-1"
    category: "blanket"
    position: [0.15, 0.72, 0.08]
    material: "wool"
    state: "rolled"
