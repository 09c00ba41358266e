name: g8b-lab-bench
batch: "grounding-r8b"
description: >
  A lab bench with a beaker of distilled water and a beaker the user has just
  filled with blue copper sulfate solution, an empty Erlenmeyer flask, a glass
  graduated cylinder, a pipette, a test tube rack holding a test tube of red
  dye and an empty test tube, a box of nitrile gloves, a pair of safety
  goggles, a Bunsen burner, a lab notebook, a black Sharpie and a wash bottle
  of ethanol.
requests:
  - text: "Bring over the beaker I just filled."
    kind: reference
    targets: [beaker-2]
  - text: "I need to measure out exactly 25 millilitres."
    kind: use
    targets: [cylinder-1, pipette-1]
  - text: "Any container with liquid in it that isn't just water."
    kind: combined
    targets: [beaker-2, tube-1, bottle-1]
  - text: "I've got to label all these tubes."
    kind: need
    targets: [marker-1]
  - text: "I'm about to heat this and I don't want anything splashing in my eyes."
    kind: need
    targets: [goggles-1]
  - text: "The Sharpie or the notebook, either one."
    kind: alternative
    targets: [marker-1, notebook-1]
  - text: "Which of these is flammable? Hand it to me carefully."
    kind: property
    targets: [bottle-1]
    why: Ethanol is the flammable thing; the burner is a heat source, not a flammable substance.
  - text: "A bit of glassware, not a beaker."
    kind: negation
    targets: [flask-1, cylinder-1, tube-1, tube-2]
    why: The pipette's material is not given.
objects:
  - id: beaker-1
    category: beaker
    contents: distilled water
    position: [-0.40, 0.30, 0.05]
  - id: beaker-2
    category: beaker
    contents: copper sulfate solution
    color: blue
    position: [-0.30, 0.30, 0.05]
  - id: flask-1
    category: flask
    kind: erlenmeyer
    state: empty
    position: [-0.18, 0.35, 0.07]
  - id: cylinder-1
    category: graduated cylinder
    material: glass
    position: [-0.08, 0.40, 0.12]
  - id: pipette-1
    category: pipette
    position: [0.00, 0.15, 0.01]
  - id: rack-1
    category: test tube rack
    position: [0.15, 0.40, 0.04]
  - id: tube-1
    category: test tube
    contents: red dye
    position: [0.13, 0.40, 0.08]
    in: rack-1
  - id: tube-2
    category: test tube
    state: empty
    position: [0.17, 0.40, 0.08]
    in: rack-1
  - id: box-1
    category: box
    contents: nitrile gloves
    position: [0.35, 0.50, 0.05]
  - id: goggles-1
    category: goggles
    kind: safety goggles
    position: [0.30, 0.15, 0.03]
  - id: burner-1
    category: bunsen burner
    position: [0.45, 0.35, 0.07]
  - id: notebook-1
    category: notebook
    kind: lab notebook
    position: [-0.20, 0.08, 0.01]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [-0.10, 0.08, 0.01]
  - id: bottle-1
    category: wash bottle
    contents: ethanol
    position: [0.50, 0.15, 0.09]
