name: "g3a-craft-table"
batch: "grounding-r3a"
description: >
  A craft table with orange-handled scissors, an Elmer's glue stick, a hot glue
  gun, a jar of gold glitter, a stack of construction paper, a box of Crayola
  crayons, a red marker, a green marker, a roll of washi tape, a pink ribbon
  and a blue ball of yarn.
requests:
  - text: "I need something I can tie this bow with"
    kind: "use"
    targets: ["ribbon-1", "yarn-1"]
  - text: "where did the crayolas go"
    kind: "brand"
    targets: ["crayons-1"]
  - text: "any glue except the glue gun, the kids shouldn't use that"
    kind: "negation"
    targets: ["glue-1"]
  - text: "ooh, something sparkly for the card?"
    kind: "property"
    targets: ["glitter-1"]
  - text: "something to colour with that isn't a crayon"
    kind: "combined"
    targets: ["marker-1", "marker-2"]
  - text: "is there a paintbrush somewhere?"
    kind: "category"
    targets: []
    why: "no paintbrush on the table"
objects:
  - id: "scissors-1"
    category: "scissors"
    color: "orange"
    position: [-0.45, 0.2, 0.01]
  - id: "glue-1"
    category: "glue stick"
    brand: "elmer's"
    position: [-0.3, 0.3, 0.03]
  - id: "gluegun-1"
    category: "glue gun"
    position: [0.45, 0.55, 0.06]
  - id: "glitter-1"
    category: "jar"
    contents: "glitter"
    color: "gold"
    position: [0.1, 0.5, 0.04]
  - id: "paper-1"
    category: "construction paper"
    position: [0.0, 0.25, 0.01]
  - id: "crayons-1"
    category: "box"
    brand: "crayola"
    contents: "crayons"
    position: [-0.15, 0.5, 0.02]
  - id: "marker-1"
    category: "marker"
    color: "red"
    rests_on: "paper-1"
    position: [-0.02, 0.24, 0.025]
  - id: "marker-2"
    category: "marker"
    color: "green"
    position: [0.15, 0.2, 0.01]
  - id: "tape-1"
    category: "washi tape"
    position: [0.3, 0.25, 0.015]
  - id: "ribbon-1"
    category: "ribbon"
    color: "pink"
    position: [0.35, 0.4, 0.01]
  - id: "yarn-1"
    category: "yarn"
    color: "blue"
    position: [-0.4, 0.55, 0.04]
