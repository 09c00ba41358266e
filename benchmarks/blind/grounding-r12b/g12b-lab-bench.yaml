name: g12b-lab-bench
batch: "grounding-r12b"
description: >
  A chemistry lab bench. There are a beaker of distilled water, a flask of
  ethanol with a flammable label, an empty graduated cylinder, a plastic wash
  bottle, a box of nitrile gloves, a pair of safety goggles and a Bunsen burner.
  A test tube rack holds three test tubes: one with blue copper sulfate
  solution and two empty. A Sharpie and a lab notebook lie by the rack, and
  someone has left a paper cup of Starbucks coffee at the end of the bench.
requests:
  - text: I need to label these tubes before I forget which is which
    kind: use
    targets: [marker-1]
  - text: whichever test tube isn't empty
    kind: negation
    targets: [tube-1]
  - text: who left that coffee there? get it off my bench
    kind: reference
    targets: [cup-1]
  - text: I'm about to handle the copper sulfate and I've got bare hands
    kind: need
    targets: [box-1]
  - text: hand me a piece of glassware
    kind: category
    targets: [beaker-1, flask-1, cylinder-1, tube-1, tube-2, tube-3]
    why: the wash bottle is plastic
  - text: the beaker or the graduated cylinder, I'm not fussy
    kind: alternative
    targets: [beaker-1, cylinder-1]
  - text: something empty I can measure 50 ml in
    kind: combined
    targets: [cylinder-1]
    why: the graduated cylinder is the empty measuring vessel; the beaker is full
objects:
  - {id: beaker-1, category: beaker, contents: distilled water, material: glass, position: [-0.50, 0.35, 0.06]}
  - {id: flask-1, category: flask, contents: ethanol, material: glass, label: flammable, position: [-0.38, 0.40, 0.09]}
  - {id: cylinder-1, category: graduated cylinder, state: empty, material: glass, position: [-0.26, 0.40, 0.12]}
  - {id: bottle-1, category: wash bottle, material: plastic, position: [-0.14, 0.42, 0.09]}
  - {id: box-1, category: box, contents: nitrile gloves, position: [0.00, 0.50, 0.05]}
  - {id: goggles-1, category: safety goggles, position: [0.14, 0.15, 0.03]}
  - {id: burner-1, category: bunsen burner, position: [0.30, 0.45, 0.07]}
  - {id: rack-1, category: test tube rack, position: [0.00, 0.25, 0.04]}
  - {id: tube-1, category: test tube, contents: copper sulfate solution, color: blue, material: glass, in: rack-1, position: [-0.04, 0.25, 0.07]}
  - {id: tube-2, category: test tube, state: empty, material: glass, in: rack-1, position: [0.00, 0.25, 0.07]}
  - {id: tube-3, category: test tube, state: empty, material: glass, in: rack-1, position: [0.04, 0.25, 0.07]}
  - {id: marker-1, category: marker, brand: sharpie, position: [0.12, 0.26, 0.01]}
  - {id: notebook-1, category: notebook, position: [0.22, 0.22, 0.01]}
  - {id: cup-1, category: cup, brand: starbucks, contents: coffee, material: paper, position: [0.58, 0.30, 0.07]}
