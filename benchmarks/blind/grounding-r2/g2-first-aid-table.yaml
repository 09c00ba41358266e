name: "g2-first-aid-table"
batch: "grounding-r2"
description: "First-aid supplies spread on a table: box of Band-Aid plasters, roll of white gauze, bottle of Tylenol, bottle of Advil, tube of Neosporin ointment, brown bottle of hydrogen peroxide, tweezers, small scissors, an instant cold pack, a digital thermometer, and a pair of blue latex gloves."
requests:
  - text: "I've got a splitting headache"
    kind: "need"
    targets: ["tylenol-1", "advil-1"]
  - text: "something to get this splinter out"
    kind: "use"
    targets: ["tweezers-1"]
  - text: "could you pass me the Neosporin?"
    kind: "brand"
    targets: ["neosporin-1"]
  - text: "a painkiller that's not the Advil"
    kind: "negation"
    targets: ["tylenol-1"]
  - text: "do we have an antihistamine?"
    kind: "category"
    targets: []
    why: "no allergy medicine on the table"
objects:
  - id: "bandaid-1"
    category: "box"
    position: [-0.45, 0.3, 0.03]
    brand: "band-aid"
    contents: "plasters"
  - id: "gauze-1"
    category: "gauze"
    position: [-0.3, 0.3, 0.03]
    color: "white"
    kind: "roll"
  - id: "tylenol-1"
    category: "bottle"
    position: [-0.15, 0.35, 0.05]
    brand: "tylenol"
    contents: "acetaminophen"
  - id: "advil-1"
    category: "bottle"
    position: [-0.03, 0.35, 0.05]
    brand: "advil"
    contents: "ibuprofen"
  - id: "neosporin-1"
    category: "tube"
    position: [0.1, 0.25, 0.01]
    brand: "neosporin"
    contents: "antibiotic ointment"
  - id: "peroxide-1"
    category: "bottle"
    position: [0.22, 0.4, 0.09]
    contents: "hydrogen peroxide"
    color: "brown"
  - id: "tweezers-1"
    category: "tweezers"
    position: [0.28, 0.2, 0.005]
  - id: "scissors-1"
    category: "scissors"
    position: [0.4, 0.22, 0.01]
    size: 1
  - id: "coldpack-1"
    category: "cold pack"
    position: [-0.22, 0.14, 0.02]
    kind: "instant"
  - id: "thermo-1"
    category: "thermometer"
    position: [0.0, 0.14, 0.01]
    kind: "digital"
  - id: "gloves-1"
    category: "gloves"
    position: [0.45, 0.45, 0.01]
    color: "blue"
    material: "latex"
