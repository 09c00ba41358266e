name: "r3a-typos-craft"
style: "typos"
batch: "reading-r3a"
description: >
  Craft tabel: a glue gun, five sheets of colourd paper in a pile - from the
  botom up red, orange, yelow, grean and blu - a pot of glitter, a pair of
  sissors and a ruller. The pile is on the left, the glue gun at the back, the
  rest is sort of in the midle and rigth.
requests:
  - text: "the green sheet"
    targets: ["sheet-4"]
  - text: "the scissors"
    targets: ["scissors-1"]
  - text: "the glitter"
    targets: ["pot-1"]
  - text: "the bottom sheet of paper"
    targets: ["sheet-1"]
  - text: "a stapler"
    targets: []
objects:
  - id: "sheet-1"
    category: "paper"
    position: [-0.300, 0.400, 0.001]
    color: "red"
    rests_on: "table"
  - id: "sheet-2"
    category: "paper"
    position: [-0.300, 0.400, 0.002]
    color: "orange"
    rests_on: "sheet-1"
  - id: "sheet-3"
    category: "paper"
    position: [-0.300, 0.400, 0.003]
    color: "yellow"
    rests_on: "sheet-2"
  - id: "sheet-4"
    category: "paper"
    position: [-0.300, 0.400, 0.004]
    color: "green"
    rests_on: "sheet-3"
  - id: "sheet-5"
    category: "paper"
    position: [-0.300, 0.400, 0.005]
    color: "blue"
    rests_on: "sheet-4"
  - id: "gun-1"
    category: "glue gun"
    position: [0.000, 0.750, 0.050]
  - id: "pot-1"
    category: "pot"
    position: [0.150, 0.400, 0.030]
    contents: "glitter"
  - id: "scissors-1"
    category: "scissors"
    position: [0.300, 0.300, 0.010]
  - id: "ruler-1"
    category: "ruler"
    position: [0.100, 0.200, 0.005]
