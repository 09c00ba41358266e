name: g11b-electronics-bench
batch: "grounding-r11b"
description: >
  An electronics workbench with a soldering iron that is switched on and hot, a
  spool of solder, a Fluke multimeter, an Arduino board, a pair of wire
  cutters, a pair of wire strippers, a roll of black electrical tape, a small
  tray of resistors, a magnifying glass, an Energizer 9-volt battery, a can of
  Red Bull, and a USB cable.
requests:
  - text: "Is there some way to tell if this battery is dead?"
    kind: use
    targets: [multimeter-1]
  - text: "Which thing here could burn me?"
    kind: property
    targets: [iron-1]
  - text: "I set that Red Bull down somewhere, can I have it back?"
    kind: reference
    targets: [can-1]
  - text: "I need a cutting tool."
    kind: category
    targets: [cutters-1, strippers-1]
    why: "Wire strippers have cutting jaws as well."
  - text: "The color bands on these tiny resistors are impossible to read."
    kind: need
    targets: [magnifier-1]
  - text: "I need the Energizer for this circuit."
    kind: brand
    targets: [battery-1]
  - text: "The tape or the cutters, I'm finishing this splice."
    kind: alternative
    targets: [tape-1, cutters-1]
  - text: "Something black and sticky."
    kind: combined
    targets: [tape-1]
objects:
  - id: iron-1
    category: soldering iron
    state: hot
    position: [-0.40, 0.35, 0.03]
  - id: spool-1
    category: spool
    contents: solder
    position: [-0.30, 0.45, 0.03]
  - id: multimeter-1
    category: multimeter
    brand: "fluke"
    position: [-0.15, 0.40, 0.03]
  - id: board-1
    category: circuit board
    brand: "arduino"
    position: [0.00, 0.25, 0.01]
  - id: cutters-1
    category: wire cutters
    position: [0.12, 0.12, 0.01]
  - id: strippers-1
    category: wire strippers
    position: [0.20, 0.14, 0.01]
  - id: tape-1
    category: electrical tape
    color: black
    position: [0.30, 0.20, 0.02]
  - id: tray-1
    category: tray
    contents: resistors
    position: [0.15, 0.40, 0.01]
  - id: magnifier-1
    category: magnifying glass
    position: [-0.10, 0.12, 0.01]
  - id: battery-1
    category: battery
    brand: "energizer"
    kind: 9-volt
    position: [0.35, 0.35, 0.02]
  - id: can-1
    category: can
    brand: "red bull"
    contents: energy drink
    position: [0.45, 0.45, 0.07]
  - id: cable-1
    category: usb cable
    position: [0.05, 0.45, 0.01]
