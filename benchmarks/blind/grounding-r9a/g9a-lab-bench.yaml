name: g9a-lab-bench
batch: "grounding-r9a"
description: >
  A lab bench with a beaker of distilled water, a flask of blue copper sulfate
  solution, a wash bottle of ethanol, a pipette, a rack of three empty test
  tubes, a Bunsen burner, a pair of tongs, a box of Kimwipes, a pair of nitrile
  gloves, a Sharpie, and a lab notebook.
requests:
  - text: some glassware
    kind: category
    targets: [beaker-1, flask-1, tube-1, tube-2, tube-3]
  - text: the blue solution
    kind: property
    targets: [flask-1]
  - text: I spilled a drop, pass me the Kimwipes
    kind: brand
    targets: [wipes-1]
  - text: I need to label these tubes
    kind: need
    targets: [marker-1]
  - text: something to pick up a hot crucible
    kind: use
    targets: [tongs-1]
  - text: a container with liquid in it, but not the water
    kind: negation
    targets: [flask-1, washbottle-1]
  - text: one of those tubes, the empty ones
    kind: reference
    targets: [tube-1, tube-2, tube-3]
  - text: a flammable liquid I can use to clean the bench
    kind: combined
    targets: [washbottle-1]
objects:
  - {id: beaker-1, category: beaker, contents: distilled water, material: glass, position: [-0.40, 0.30, 0.06]}
  - {id: flask-1, category: flask, contents: copper sulfate solution, color: blue, material: glass, position: [-0.25, 0.35, 0.09]}
  - {id: washbottle-1, category: wash bottle, contents: ethanol, position: [-0.10, 0.25, 0.09]}
  - {id: pipette-1, category: pipette, position: [0.00, 0.15, 0.01]}
  - {id: rack-1, category: test tube rack, position: [0.15, 0.35, 0.05]}
  - {id: tube-1, category: test tube, state: empty, material: glass, in: rack-1, position: [0.12, 0.35, 0.08]}
  - {id: tube-2, category: test tube, state: empty, material: glass, in: rack-1, position: [0.15, 0.35, 0.08]}
  - {id: tube-3, category: test tube, state: empty, material: glass, in: rack-1, position: [0.18, 0.35, 0.08]}
  - {id: burner-1, category: bunsen burner, position: [0.30, 0.45, 0.08]}
  - {id: tongs-1, category: tongs, position: [0.35, 0.20, 0.01]}
  - {id: wipes-1, category: tissue box, brand: kimwipes, position: [0.45, 0.35, 0.05]}
  - {id: gloves-1, category: gloves, material: nitrile, position: [0.50, 0.20, 0.01]}
  - {id: marker-1, category: marker, brand: sharpie, position: [0.55, 0.15, 0.01]}
  - {id: notebook-1, category: notebook, position: [0.60, 0.30, 0.01]}
