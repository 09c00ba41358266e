name: g9b-lab-bench
batch: "grounding-r9b"
description: >
  A biology lab bench. There are three beakers: one with distilled water, one
  with saline, and one empty. A rack holds two test tubes with blue dye. There is
  a Pipetman pipette, a box of nitrile gloves, a squeeze bottle of 70% ethanol,
  a lab notebook, a Sharpie, a pair of forceps and a roll of lab tape. A half-
  finished cup of Starbucks coffee sits at the edge where it shouldn't be.
requests:
  - text: a beaker that has something in it
    kind: combined
    targets: [beaker-1, beaker-2]
  - text: I need to disinfect the bench before we start
    kind: need
    targets: [bottle-1]
  - text: the empty one, please, I'm going to weigh into it
    kind: reference
    targets: [beaker-3]
  - text: something to label these tubes with
    kind: use
    targets: [marker-1, tape-1]
  - text: anything flammable on the bench?
    kind: property
    targets: [bottle-1]
    why: the ethanol is the flammable thing
  - text: whose Starbucks is this, get it off my bench
    kind: brand
    targets: [cup-1]
  - text: gloves, or the forceps if there aren't any gloves
    kind: alternative
    targets: [box-1, forceps-1]
objects:
  - {id: beaker-1, category: beaker, contents: distilled water, position: [-0.35, 0.25, 0.06]}
  - {id: beaker-2, category: beaker, contents: saline, position: [-0.25, 0.25, 0.06]}
  - {id: beaker-3, category: beaker, state: empty, position: [-0.15, 0.25, 0.06]}
  - {id: rack-1, category: test tube rack, position: [0.00, 0.35, 0.05]}
  - {id: tube-1, category: test tube, contents: blue dye, in: rack-1, position: [-0.02, 0.35, 0.08]}
  - {id: tube-2, category: test tube, contents: blue dye, in: rack-1, position: [0.02, 0.35, 0.08]}
  - {id: pipette-1, category: pipette, brand: pipetman, position: [0.15, 0.15, 0.02]}
  - {id: box-1, category: box, contents: nitrile gloves, position: [0.30, 0.40, 0.05]}
  - {id: bottle-1, category: squeeze bottle, contents: ethanol, position: [0.40, 0.25, 0.09]}
  - {id: notebook-1, category: notebook, position: [-0.30, 0.05, 0.01]}
  - {id: marker-1, category: marker, brand: sharpie, position: [-0.15, 0.08, 0.01]}
  - {id: forceps-1, category: forceps, position: [0.05, 0.08, 0.01]}
  - {id: tape-1, category: tape, kind: lab tape, position: [0.20, 0.05, 0.02]}
  - {id: cup-1, category: cup, brand: starbucks, contents: coffee, position: [0.50, 0.05, 0.07]}
