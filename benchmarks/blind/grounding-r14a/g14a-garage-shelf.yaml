name: g14a-garage-shelf
batch: "grounding-r14a"
description: >
  On the garage workbench there is a red gas can, a jug of Prestone
  antifreeze, a bottle of Castrol motor oil, a tire pressure gauge, an
  adjustable wrench and a socket set in its case. There is also a silver roll
  of duct tape, a Maglite flashlight, a pair of work gloves, a bungee cord and
  a can of black Rust-Oleum spray paint.
requests:
  - text: "Something to check whether the tires are low"
    kind: use
    targets: [gauge-1]
  - text: "Something black I can spray over this rusty bracket"
    kind: combined
    targets: [spray-1]
  - text: "It's pitch black under the car, I can't see the bolt."
    kind: need
    targets: [flashlight-1]
  - text: "Is anything here flammable? I want it away from the heater."
    kind: property
    targets: [gascan-1, spray-1, oil-1]
    why: gasoline and aerosol paint are flammable; motor oil burns too
  - text: "Tape, but not the duct tape"
    kind: negation
    targets: []
    why: the duct tape is the only tape
  - text: "Got any coolant for the radiator?"
    kind: category
    targets: [jug-1]
    why: antifreeze is engine coolant
  - text: "Something silver and sticky to patch this hose"
    kind: combined
    targets: [tape-1]
  - text: "Those gloves I left up there, toss them down."
    kind: reference
    targets: [gloves-1]
objects:
  - id: gascan-1
    category: gas can
    color: red
    contents: gasoline
    position: [-0.45, 0.45, 0.15]
  - id: jug-1
    category: jug
    brand: prestone
    contents: antifreeze
    position: [-0.30, 0.45, 0.15]
  - id: oil-1
    category: bottle
    brand: castrol
    contents: motor oil
    position: [-0.18, 0.45, 0.11]
  - id: gauge-1
    category: tire pressure gauge
    position: [-0.05, 0.15, 0.01]
  - id: wrench-1
    category: wrench
    kind: adjustable
    position: [0.05, 0.15, 0.01]
  - id: case-1
    category: socket set
    position: [0.15, 0.35, 0.04]
  - id: tape-1
    category: duct tape
    color: silver
    position: [0.25, 0.25, 0.03]
  - id: flashlight-1
    category: flashlight
    brand: maglite
    position: [0.32, 0.12, 0.02]
  - id: gloves-1
    category: gloves
    kind: work
    position: [0.40, 0.30, 0.02]
  - id: cord-1
    category: bungee cord
    position: [0.45, 0.15, 0.01]
  - id: spray-1
    category: spray paint
    brand: rust-oleum
    color: black
    position: [0.45, 0.45, 0.10]
