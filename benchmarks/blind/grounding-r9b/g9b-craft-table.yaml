name: g9b-craft-table
batch: "grounding-r9b"
description: >
  A craft table. There is a bottle of Elmer's glue, a purple glue stick, a pair
  of pinking shears and a small pair of kids' safety scissors. A jar holds a
  bundle of Crayola markers, and a tin holds colored pencils. Loose on the table
  are a sheet of red construction paper, a sheet of blue construction paper, a
  ball of yarn, a tub of glitter, and a hot glue gun that is plugged in and hot.
requests:
  - text: the glue, but not the stick, the runny kind
    kind: negation
    targets: [bottle-1]
  - text: careful, it's hot, just unplug that thing and pass it over
    kind: reference
    targets: [gun-1]
  - text: something to cut the paper with
    kind: use
    targets: [shears-1, scissors-1]
  - text: something that would make this card sparkle
    kind: property
    targets: [tub-1]
  - text: red paper or blue, I'll take whatever
    kind: alternative
    targets: [paper-1, paper-2]
  - text: scissors my five-year-old can use safely
    kind: combined
    targets: [scissors-1]
  - text: the Crayolas
    kind: brand
    targets: [markers-1]
objects:
  - {id: bottle-1, category: glue, brand: elmer's, kind: liquid, position: [-0.35, 0.20, 0.07]}
  - {id: stick-1, category: glue stick, color: purple, position: [-0.25, 0.15, 0.02]}
  - {id: shears-1, category: pinking shears, position: [-0.10, 0.10, 0.01]}
  - {id: scissors-1, category: scissors, kind: safety, size: 1, position: [0.00, 0.10, 0.01]}
  - {id: jar-1, category: jar, position: [0.15, 0.35, 0.07]}
  - {id: markers-1, category: markers, brand: crayola, in: jar-1, position: [0.15, 0.35, 0.10]}
  - {id: tin-1, category: tin, position: [0.30, 0.35, 0.04]}
  - {id: pencils-1, category: colored pencils, in: tin-1, position: [0.30, 0.35, 0.05]}
  - {id: paper-1, category: construction paper, color: red, position: [-0.15, 0.30, 0.00]}
  - {id: paper-2, category: construction paper, color: blue, position: [0.00, 0.30, 0.00]}
  - {id: yarn-1, category: yarn, position: [0.40, 0.15, 0.04]}
  - {id: tub-1, category: tub, contents: glitter, position: [0.25, 0.15, 0.03]}
  - {id: gun-1, category: glue gun, state: hot, position: [0.45, 0.45, 0.06]}
