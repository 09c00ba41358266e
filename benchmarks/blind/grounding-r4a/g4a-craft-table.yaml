name: g4a-craft-table
batch: "grounding-r4a"
description: >
  A craft table with a pair of Fiskars scissors with orange handles, a pair of
  pinking shears, a glue stick, a bottle of Elmer's glue, a jar of water with
  two paintbrushes soaking in it, a box of Crayola crayons, a pack of coloured
  construction paper, a roll of washi tape, a hot glue gun that is plugged in
  and hot, and a ball of red yarn.
requests:
  - text: what can I stick these sequins on with?
    kind: use
    targets: [gluestick-1, bottle-1, gun-1]
    why: any of the three glues would hold sequins; washi tape would not
  - text: anything sharp? keep it away from the little one
    kind: property
    targets: [scissors-1, shears-1]
  - text: a pair of scissors, but not the orange ones
    kind: negation
    targets: [shears-1]
    why: pinking shears are a kind of scissors
  - text: pass the Crayolas over here
    kind: brand
    targets: [box-1]
  - text: I need a glue that isn't hot and won't drip all over the card
    kind: combined
    targets: [gluestick-1]
    why: the glue gun is hot and the liquid Elmer's can drip; the glue stick is neither
  - text: the brushes are soaking in that jar, fish one out for me
    kind: reference
    targets: [brush-1, brush-2]
  - text: I need some paper for the card
    kind: category
    targets: [paper-1]
  - text: yarn or washi tape, I've got to make a loop to hang this up
    kind: alternative
    targets: [yarn-1, tape-1]
objects:
  - id: scissors-1
    category: scissors
    brand: fiskars
    color: orange
    position: [-0.45, 0.20, 0.01]
  - id: shears-1
    category: pinking shears
    position: [-0.35, 0.25, 0.01]
  - id: gluestick-1
    category: glue stick
    position: [-0.20, 0.15, 0.02]
  - id: bottle-1
    category: bottle
    brand: elmer's
    contents: glue
    position: [-0.12, 0.30, 0.08]
  - id: jar-1
    category: jar
    contents: water
    position: [0.05, 0.45, 0.07]
  - id: brush-1
    category: paintbrush
    in: jar-1
    position: [0.04, 0.45, 0.12]
  - id: brush-2
    category: paintbrush
    in: jar-1
    position: [0.06, 0.46, 0.12]
  - id: box-1
    category: box
    brand: crayola
    contents: crayons
    position: [0.20, 0.20, 0.02]
  - id: paper-1
    category: construction paper
    color: assorted
    position: [0.00, 0.20, 0.01]
  - id: tape-1
    category: washi tape
    position: [0.30, 0.35, 0.02]
  - id: gun-1
    category: glue gun
    state: hot
    position: [0.45, 0.45, 0.06]
  - id: yarn-1
    category: yarn
    color: red
    position: [0.45, 0.15, 0.04]
