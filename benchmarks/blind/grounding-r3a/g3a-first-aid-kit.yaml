name: "g3a-first-aid-kit"
batch: "grounding-r3a"
description: >
  An open first-aid kit on a table, its contents laid out: a box of Band-Aid
  bandages, a pack of gauze pads, a roll of medical tape, a packet of
  antiseptic wipes, a tube of Neosporin, a bottle of Advil, a bottle of
  Tylenol, tweezers, a thermometer, an instant cold pack and a pair of medical
  scissors.
requests:
  - text: "ow ow, I just cut my finger on the can lid"
    kind: "need"
    targets: ["bandaids-1", "gauze-1", "wipes-1", "neosporin-1"]
    why: "anything to clean, treat or cover a small cut"
  - text: "do we have a painkiller in there?"
    kind: "category"
    targets: ["advil-1", "tylenol-1"]
  - text: "a painkiller but not the Advil, I can't take ibuprofen"
    kind: "negation"
    targets: ["tylenol-1"]
  - text: "something to pull a splinter out with?"
    kind: "use"
    targets: ["tweezers-1"]
  - text: "anything cold in there? I banged my head on the cupboard"
    kind: "property"
    targets: ["coldpack-1"]
  - text: "a band-aid or some gauze, whatever"
    kind: "alternative"
    targets: ["bandaids-1", "gauze-1"]
objects:
  - id: "kit-1"
    category: "first-aid kit"
    state: "open"
    position: [0.0, 0.6, 0.04]
  - id: "bandaids-1"
    category: "box"
    brand: "band-aid"
    contents: "bandages"
    position: [-0.4, 0.2, 0.02]
  - id: "gauze-1"
    category: "gauze pads"
    position: [-0.3, 0.3, 0.01]
  - id: "tape-1"
    category: "medical tape"
    position: [-0.2, 0.15, 0.02]
  - id: "wipes-1"
    category: "antiseptic wipes"
    position: [-0.1, 0.3, 0.01]
  - id: "neosporin-1"
    category: "tube"
    brand: "neosporin"
    contents: "antibiotic ointment"
    position: [0.0, 0.2, 0.015]
  - id: "advil-1"
    category: "pill bottle"
    brand: "advil"
    contents: "ibuprofen"
    position: [0.1, 0.35, 0.04]
  - id: "tylenol-1"
    category: "pill bottle"
    brand: "tylenol"
    contents: "acetaminophen"
    position: [0.18, 0.35, 0.04]
  - id: "tweezers-1"
    category: "tweezers"
    position: [0.3, 0.15, 0.005]
  - id: "thermometer-1"
    category: "thermometer"
    position: [0.4, 0.25, 0.01]
  - id: "coldpack-1"
    category: "cold pack"
    kind: "instant"
    position: [0.45, 0.45, 0.02]
  - id: "scissors-1"
    category: "scissors"
    kind: "medical"
    position: [0.25, 0.5, 0.01]
