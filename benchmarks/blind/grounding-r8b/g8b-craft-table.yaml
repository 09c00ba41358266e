name: g8b-craft-table
batch: "grounding-r8b"
description: >
  A craft table with a pair of orange Fiskars scissors, a pair of pinking
  shears, an Elmer's glue stick, a hot glue gun, a stack of construction
  paper, a jar of gold glitter, a jar of buttons, a paintbrush standing in a
  cup of murky water, a Crayola watercolor set, a box of Crayola markers, a
  roll of floral washi tape and a metal ruler.
requests:
  - text: "I need these two bits of card to stay stuck together."
    kind: use
    targets: [glue-1, glue-2, tape-1]
  - text: "Where did the Fiskars go?"
    kind: brand
    targets: [scissors-1]
  - text: "Scissors, but not the zigzag ones."
    kind: negation
    targets: [scissors-1]
    why: Pinking shears cut a zigzag edge.
  - text: "Something sparkly for the card."
    kind: property
    targets: [jar-1]
  - text: "That water's filthy, bring me what it's in."
    kind: reference
    targets: [cup-1]
  - text: "The markers or the paints, I want to add some colour."
    kind: alternative
    targets: [box-1, paint-1]
  - text: "Something Crayola that isn't paint."
    kind: combined
    targets: [box-1]
  - text: "I want a nice straight line across this sheet."
    kind: need
    targets: [ruler-1]
objects:
  - id: scissors-1
    category: scissors
    brand: fiskars
    color: orange
    position: [-0.45, 0.15, 0.01]
  - id: shears-1
    category: pinking shears
    position: [-0.38, 0.20, 0.01]
  - id: glue-1
    category: glue stick
    brand: elmer's
    position: [-0.25, 0.30, 0.05]
  - id: glue-2
    category: glue gun
    kind: hot glue
    position: [-0.15, 0.45, 0.06]
  - id: paper-1
    category: paper
    kind: construction paper
    position: [0.00, 0.15, 0.01]
  - id: jar-1
    category: jar
    contents: glitter
    color: gold
    position: [0.15, 0.40, 0.04]
  - id: jar-2
    category: jar
    contents: buttons
    position: [0.22, 0.42, 0.04]
  - id: cup-1
    category: cup
    contents: water
    state: dirty
    position: [0.35, 0.30, 0.05]
  - id: brush-1
    category: paintbrush
    position: [0.35, 0.30, 0.10]
    in: cup-1
  - id: paint-1
    category: watercolor set
    brand: crayola
    position: [0.30, 0.10, 0.01]
  - id: box-1
    category: box
    brand: crayola
    contents: markers
    position: [0.45, 0.15, 0.02]
  - id: tape-1
    category: tape
    kind: washi tape
    pattern: floral
    position: [0.50, 0.40, 0.02]
  - id: ruler-1
    category: ruler
    material: metal
    position: [0.10, 0.05, 0.005]
