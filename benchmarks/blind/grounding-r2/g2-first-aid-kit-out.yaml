name: "g2-first-aid-kit-out"
batch: "grounding-r2"
description: "Someone emptied the first-aid kit onto the kitchen table: a roll of medical tape, an ACE elastic bandage, a tube of hydrocortisone cream, a bottle of Benadryl, a pink bottle of calamine lotion, a packet of alcohol wipes, a card of safety pins, a heating pad, a bottle of Visine eye drops and a bottle of store-brand ibuprofen."
requests:
  - text: "these mosquito bites itch like crazy"
    kind: "need"
    targets: ["hydro-1", "calamine-1", "benadryl-1"]
    why: "Benadryl is an antihistamine taken for itching; the creams go on the bites"
  - text: "my eyes are so dry and red"
    kind: "need"
    targets: ["visine-1"]
  - text: "something to clean a cut"
    kind: "use"
    targets: ["wipes-1"]
  - text: "I pulled a muscle in my back"
    kind: "need"
    targets: ["heat-1", "ibu-1"]
    why: "both a heating pad and a painkiller are usual for a pulled muscle"
  - text: "a heating pad or an ice pack"
    kind: "alternative"
    targets: ["heat-1"]
    why: "there is no ice pack"
objects:
  - id: "mtape-1"
    category: "tape"
    position: [-0.45, 0.3, 0.02]
    kind: "medical"
  - id: "ace-1"
    category: "bandage"
    position: [-0.3, 0.3, 0.04]
    brand: "ace"
    kind: "elastic"
  - id: "hydro-1"
    category: "tube"
    position: [-0.15, 0.25, 0.01]
    contents: "hydrocortisone cream"
  - id: "benadryl-1"
    category: "bottle"
    position: [0.0, 0.35, 0.06]
    brand: "benadryl"
    contents: "antihistamine"
  - id: "calamine-1"
    category: "bottle"
    position: [0.15, 0.35, 0.08]
    contents: "calamine lotion"
    color: "pink"
  - id: "wipes-1"
    category: "packet"
    position: [0.3, 0.22, 0.01]
    contents: "alcohol wipes"
  - id: "pins-1"
    category: "safety pin"
    position: [0.42, 0.2, 0.003]
    quantity: "card"
  - id: "heat-1"
    category: "heating pad"
    position: [0.25, 0.6, 0.02]
  - id: "visine-1"
    category: "bottle"
    position: [-0.4, 0.55, 0.04]
    brand: "visine"
    contents: "eye drops"
  - id: "ibu-1"
    category: "bottle"
    position: [-0.2, 0.55, 0.06]
    contents: "ibuprofen"
    kind: "store-brand"
