name: g7a-electronics-bench
batch: "grounding-r7a"
description: >
  An electronics hobby bench. A hot soldering iron sits in its stand next to a
  spool of solder. There is a Fluke multimeter, a pair of needle-nose pliers, a
  pair of wire cutters, a blue Arduino Uno board, a USB cable, a 9-volt
  battery, a small plastic box of resistors, a roll of black electrical tape, a
  pair of tweezers, a cold can of Red Bull and a magnifying glass.
requests:
  - kind: brand
    text: where's the Fluke? I need to check this voltage
    targets: [meter-1]
  - kind: property
    text: which thing here is hot? I don't want to touch it
    targets: [iron-1]
  - kind: use
    text: I've got to snip this wire
    targets: [cutters-1]
  - kind: combined
    text: a cold drink with some caffeine in it
    targets: [can-1]
  - kind: negation
    text: something to grip this with, but not the tweezers
    targets: [pliers-1]
  - kind: category
    text: some kind of tape, please
    targets: [tape-1]
  - kind: reference
    text: the little blue board, bring it here
    targets: [board-1]
  - kind: alternative
    text: tweezers or needle-nose, this chip is tiny
    targets: [tweezers-1, pliers-1]
objects:
  - id: stand-1
    category: soldering stand
    position: [-0.45, 0.45, 0.04]
  - id: iron-1
    category: soldering iron
    state: hot
    position: [-0.45, 0.45, 0.08]
    in: stand-1
  - id: spool-1
    category: solder
    position: [-0.30, 0.45, 0.03]
  - id: meter-1
    category: multimeter
    brand: fluke
    position: [-0.15, 0.55, 0.04]
  - id: pliers-1
    category: pliers
    kind: needle-nose
    position: [0.00, 0.20, 0.01]
  - id: cutters-1
    category: wire cutters
    position: [0.08, 0.22, 0.01]
  - id: board-1
    category: circuit board
    brand: arduino uno
    color: blue
    position: [0.15, 0.40, 0.01]
  - id: cable-1
    category: usb cable
    position: [0.25, 0.45, 0.01]
  - id: battery-1
    category: battery
    kind: 9-volt
    position: [0.30, 0.25, 0.02]
  - id: box-1
    category: box
    material: plastic
    contents: resistors
    position: [-0.20, 0.25, 0.02]
  - id: tape-1
    category: electrical tape
    color: black
    position: [0.40, 0.35, 0.02]
  - id: tweezers-1
    category: tweezers
    position: [-0.05, 0.12, 0.01]
  - id: can-1
    category: can
    brand: red bull
    contents: energy drink
    state: cold
    position: [0.50, 0.55, 0.06]
  - id: magnifier-1
    category: magnifying glass
    position: [0.50, 0.15, 0.01]
