name: g5b-electronics-bench
batch: "grounding-r5b"
description: >
  An electronics workbench with a hot soldering iron resting in its stand, a
  spool of solder, a Fluke multimeter, a pair of wire strippers, a pair of
  flush cutters, a roll of black electrical tape, a breadboard, an Arduino
  Uno, a pack of Duracell AA batteries, a tube of Loctite super glue, a
  magnifying glass, and a mug of cold coffee.
requests:
  - text: "Pass me some batteries."
    kind: category
    targets: [batteries-1]
  - text: "Heads up, what's hot on this bench?"
    kind: property
    targets: [iron-1]
  - text: "The insulation on this wire split and the copper's showing."
    kind: need
    targets: [tape-1]
    why: "Electrical tape covers exposed wire."
  - text: "Something that cuts, but not the strippers."
    kind: negation
    targets: [cutters-1]
  - text: "What can I use to check if this battery's dead?"
    kind: use
    targets: [multimeter-1]
  - text: "A cold drink that isn't coffee."
    kind: combined
    targets: []
    why: "The only drink is the cold coffee."
  - text: "The strippers or the cutters, I've got to snip this lead."
    kind: alternative
    targets: [strippers-1, cutters-1]
objects:
  - id: stand-1
    category: stand
    position: [-0.35, 0.40, 0.04]
  - id: iron-1
    category: soldering iron
    state: hot
    position: [-0.35, 0.40, 0.08]
    rests_on: stand-1
  - id: solder-1
    category: solder
    position: [-0.20, 0.45, 0.03]
  - id: multimeter-1
    category: multimeter
    brand: fluke
    position: [0.30, 0.45, 0.03]
  - id: strippers-1
    category: wire strippers
    position: [0.10, 0.15, 0.01]
  - id: cutters-1
    category: flush cutters
    position: [0.18, 0.17, 0.01]
  - id: tape-1
    category: electrical tape
    color: black
    position: [-0.10, 0.20, 0.02]
  - id: breadboard-1
    category: breadboard
    position: [0.00, 0.35, 0.005]
  - id: arduino-1
    category: circuit board
    brand: arduino
    position: [0.10, 0.38, 0.01]
  - id: batteries-1
    category: pack
    contents: batteries
    brand: duracell
    size: AA
    position: [0.40, 0.20, 0.01]
  - id: tube-1
    category: tube
    contents: super glue
    brand: loctite
    position: [-0.25, 0.15, 0.01]
  - id: magnifier-1
    category: magnifying glass
    position: [0.25, 0.60, 0.02]
  - id: mug-1
    category: mug
    contents: coffee
    state: cold
    position: [0.45, 0.60, 0.05]
