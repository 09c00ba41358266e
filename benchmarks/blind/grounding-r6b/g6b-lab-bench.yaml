name: g6b-lab-bench
batch: "grounding-r6b"
description: >
  The lab bench has a glass beaker of distilled water, a glass Erlenmeyer flask
  of blue copper sulfate solution, an empty glass graduated cylinder, a
  plastic transfer pipette, a Bunsen burner, a rack of three glass test tubes
  (one holding a red liquid, one clear saline solution, one empty), a lab
  notebook, a black Sharpie, a box of nitrile gloves, a pair of safety goggles
  and a wash bottle of ethanol.
requests:
  - text: "Pass me a piece of glassware, any will do."
    kind: category
    targets: [beaker-1, flask-1, cylinder-1, tube-1, tube-2, tube-3]
  - text: "Is there anything empty?"
    kind: property
    targets: [cylinder-1, tube-3]
  - text: "I need to measure out exactly fifty millilitres."
    kind: use
    targets: [cylinder-1]
  - text: "I've got to jot these readings down before I forget them."
    kind: need
    targets: [notebook-1, marker-1]
    why: The notebook to write in, or the Sharpie to write with.
  - text: "One of the test tubes that isn't empty."
    kind: negation
    targets: [tube-1, tube-2]
  - text: "That blue stuff, hand it over."
    kind: reference
    targets: [flask-1]
  - text: "A clear liquid, but not plain water."
    kind: combined
    targets: [tube-2, bottle-1]
    why: Saline and ethanol are clear; the beaker holds distilled water and the other tube is red.
  - text: "A Sharpie or a pen, something to label this tube."
    kind: alternative
    targets: [marker-1]
objects:
  - id: beaker-1
    category: beaker
    material: glass
    contents: distilled water
    position: [-0.45, 0.30, 0.06]
  - id: flask-1
    category: flask
    kind: erlenmeyer
    material: glass
    contents: copper sulfate solution
    color: blue
    position: [-0.32, 0.35, 0.08]
  - id: cylinder-1
    category: graduated cylinder
    material: glass
    state: empty
    position: [-0.20, 0.40, 0.12]
  - id: pipette-1
    category: pipette
    kind: transfer
    material: plastic
    position: [-0.15, 0.12, 0.01]
  - id: burner-1
    category: bunsen burner
    position: [0.00, 0.50, 0.07]
  - id: rack-1
    category: test tube rack
    position: [0.15, 0.35, 0.04]
  - id: tube-1
    category: test tube
    material: glass
    contents: red liquid
    in: rack-1
    position: [0.12, 0.35, 0.07]
  - id: tube-2
    category: test tube
    material: glass
    contents: saline solution
    color: clear
    in: rack-1
    position: [0.15, 0.35, 0.07]
  - id: tube-3
    category: test tube
    material: glass
    state: empty
    in: rack-1
    position: [0.18, 0.35, 0.07]
  - id: notebook-1
    category: notebook
    position: [0.05, 0.10, 0.01]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [0.15, 0.08, 0.01]
  - id: box-1
    category: box
    contents: nitrile gloves
    position: [0.32, 0.45, 0.05]
  - id: goggles-1
    category: safety goggles
    position: [0.30, 0.15, 0.03]
  - id: bottle-1
    category: wash bottle
    contents: ethanol
    position: [0.42, 0.30, 0.09]
