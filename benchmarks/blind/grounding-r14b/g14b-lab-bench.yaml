name: g14b-lab-bench
batch: "grounding-r14b"
description: >
  A lab bench with a beaker of distilled water, an Erlenmeyer flask of blue
  copper sulfate solution, an empty graduated cylinder, a test tube rack holding
  three test tubes (one with a red liquid in it, two empty), a Bunsen burner, a
  pair of tongs, a box of Kimwipes, a pipette, a bottle of ethanol, a pair of
  nitrile gloves, and a lab notebook.
requests:
  - text: "I need to measure out exactly ten millilitres."
    kind: use
    targets: [cylinder-1, pipette-1]
    why: "Both the graduated cylinder and the pipette measure volume; the beaker is too rough."
  - text: "Pass me a Kimwipe."
    kind: brand
    targets: [box-1]
  - text: "Get me the blue stuff."
    kind: property
    targets: [flask-1]
  - text: "A test tube, but not the red one."
    kind: negation
    targets: [tube-2, tube-3]
  - text: "This sample has to be heated up."
    kind: need
    targets: [burner-1]
  - text: "Can I have the tube I put the red dye in?"
    kind: reference
    targets: [tube-1]
  - text: "A clear liquid that isn't water."
    kind: combined
    targets: [bottle-1]
    why: "Ethanol is clear; the copper sulfate is blue and the test tube liquid is red."
  - text: "Grab me the microscope."
    kind: category
    targets: []
    why: "There is no microscope on the bench."
objects:
  - id: beaker-1
    category: beaker
    contents: distilled water
    position: [-0.50, 0.35, 0.06]
  - id: flask-1
    category: flask
    kind: erlenmeyer
    contents: copper sulfate solution
    color: blue
    position: [-0.38, 0.40, 0.08]
  - id: cylinder-1
    category: graduated cylinder
    state: empty
    position: [-0.26, 0.45, 0.12]
  - id: rack-1
    category: test tube rack
    position: [-0.05, 0.50, 0.04]
  - id: tube-1
    category: test tube
    in: rack-1
    contents: red liquid
    color: red
    position: [-0.09, 0.50, 0.08]
  - id: tube-2
    category: test tube
    in: rack-1
    state: empty
    position: [-0.05, 0.50, 0.08]
  - id: tube-3
    category: test tube
    in: rack-1
    state: empty
    position: [-0.01, 0.50, 0.08]
  - id: burner-1
    category: bunsen burner
    position: [0.15, 0.55, 0.07]
  - id: tongs-1
    category: tongs
    position: [0.20, 0.25, 0.01]
  - id: box-1
    category: box
    brand: kimwipes
    contents: tissues
    position: [0.35, 0.40, 0.05]
  - id: pipette-1
    category: pipette
    position: [0.05, 0.22, 0.01]
  - id: bottle-1
    category: bottle
    contents: ethanol
    position: [0.48, 0.50, 0.10]
  - id: gloves-1
    category: gloves
    material: nitrile
    position: [0.40, 0.18, 0.01]
  - id: notebook-1
    category: notebook
    position: [-0.20, 0.15, 0.01]
