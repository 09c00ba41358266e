name: g7a-lab-bench
batch: "grounding-r7a"
description: >
  A chemistry lab bench. There is a beaker of distilled water, a beaker of blue
  copper sulfate solution, an empty Erlenmeyer flask, a glass pipette, a test
  tube rack holding one test tube of red solution and one empty test tube, a
  pair of safety goggles, a squeeze bottle of ethanol,
  a Bunsen burner, a flint striker, a box of Kimwipes, a lab notebook and a pen.
requests:
  - kind: category
    text: I need a piece of glassware, any will do
    targets: [beaker-1, beaker-2, flask-1, pipette-1, tube-1, tube-2]
  - kind: property
    text: is anything here flammable? I want it away from the burner
    targets: [bottle-1]
  - kind: use
    text: what can I light the Bunsen with?
    targets: [striker-1]
  - kind: negation
    text: the beaker that doesn't have the blue stuff in it
    targets: [beaker-1]
  - kind: reference
    text: pass me that tube, the one with the red liquid
    targets: [tube-1]
  - kind: combined
    text: an empty glass container that isn't a test tube
    targets: [flask-1]
  - kind: alternative
    text: goggles or a face shield before I start pouring
    targets: [goggles-1]
  - kind: brand
    text: could you grab the Kimwipes?
    targets: [box-2]
objects:
  - id: beaker-1
    category: beaker
    contents: distilled water
    position: [-0.45, 0.40, 0.05]
  - id: beaker-2
    category: beaker
    contents: copper sulfate solution
    color: blue
    position: [-0.35, 0.42, 0.05]
  - id: flask-1
    category: erlenmeyer flask
    state: empty
    position: [-0.20, 0.45, 0.07]
  - id: pipette-1
    category: pipette
    material: glass
    position: [-0.10, 0.20, 0.01]
  - id: rack-1
    category: test tube rack
    position: [0.05, 0.50, 0.05]
  - id: tube-1
    category: test tube
    contents: red solution
    position: [0.03, 0.50, 0.08]
    in: rack-1
  - id: tube-2
    category: test tube
    state: empty
    position: [0.07, 0.50, 0.08]
    in: rack-1
  - id: goggles-1
    category: safety goggles
    position: [0.25, 0.15, 0.03]
  - id: bottle-1
    category: squeeze bottle
    contents: ethanol
    position: [0.35, 0.35, 0.08]
  - id: burner-1
    category: bunsen burner
    position: [0.20, 0.40, 0.07]
  - id: striker-1
    category: striker
    position: [0.30, 0.25, 0.01]
  - id: box-2
    category: box
    brand: kimwipes
    position: [0.55, 0.30, 0.05]
  - id: notebook-1
    category: notebook
    position: [-0.40, 0.15, 0.01]
  - id: pen-1
    category: pen
    position: [-0.30, 0.12, 0.01]
