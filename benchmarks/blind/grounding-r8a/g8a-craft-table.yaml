name: g8a-craft-table
batch: "grounding-r8a"
description: >
  A craft table with a pair of Fiskars scissors with orange handles, a small
  pair of pinking shears, an Elmer's glue stick, a bottle of white school glue,
  a hot glue gun, a box of Crayola crayons, a pack of colored markers, a pad of
  construction paper, a jar of googly eyes, a bundle of pipe cleaners, and a
  cup of water with two paintbrushes standing in it.
requests:
  - text: what can I cut this ribbon with?
    kind: use
    targets: [scissors-1, scissors-2]
    why: pinking shears cut ribbon too, just with a zigzag edge
  - text: Hand me the Elmer's.
    kind: brand
    targets: [glue-stick-1]
    why: only the glue stick is said to be Elmer's; the bottle's brand isn't given
  - text: Some glue, but not the hot glue gun, the kids are around.
    kind: negation
    targets: [glue-stick-1, bottle-1]
  - text: Crayons or markers, whichever.
    kind: alternative
    targets: [box-1, pack-1]
  - text: These two bits of felt need to stay stuck together.
    kind: need
    targets: [glue-stick-1, bottle-1, glue-gun-1]
  - text: One of those brushes sitting in the water, please.
    kind: reference
    targets: [brush-1, brush-2]
  - text: The orange-handled scissors, not the little ones.
    kind: combined
    targets: [scissors-1]
  - text: Pass me the thing that heats up.
    kind: property
    targets: [glue-gun-1]
objects:
  - {id: scissors-1, category: scissors, brand: fiskars, color: orange, position: [-0.50, 0.20, 0.01]}
  - {id: scissors-2, category: pinking shears, size: small, position: [-0.42, 0.28, 0.01]}
  - {id: glue-stick-1, category: glue stick, brand: elmer's, position: [-0.30, 0.15, 0.03]}
  - {id: bottle-1, category: bottle, contents: white glue, position: [-0.22, 0.35, 0.07]}
  - {id: glue-gun-1, category: hot glue gun, position: [-0.05, 0.50, 0.05]}
  - {id: box-1, category: box, brand: crayola, contents: crayons, position: [0.10, 0.25, 0.02]}
  - {id: pack-1, category: pack, contents: markers, color: assorted, position: [0.20, 0.30, 0.02]}
  - {id: paper-1, category: construction paper, position: [0.00, 0.20, 0.01]}
  - {id: jar-1, category: jar, contents: googly eyes, position: [0.35, 0.45, 0.05]}
  - {id: pipe-cleaner-1, category: pipe cleaner, arrangement: bundle, position: [0.45, 0.20, 0.01]}
  - {id: cup-1, category: cup, contents: water, position: [0.55, 0.55, 0.05]}
  - {id: brush-1, category: paintbrush, in: cup-1, position: [0.54, 0.55, 0.10]}
  - {id: brush-2, category: paintbrush, in: cup-1, position: [0.56, 0.55, 0.10]}
