name: g5a-lab-bench
batch: "grounding-r5a"
description: >
  A chemistry lab bench holds a Pyrex beaker of distilled water, an Erlenmeyer
  flask with a blue solution in it, an empty graduated cylinder, a box of
  purple nitrile gloves, a pair of safety goggles, a plastic dropper pipette, a
  test tube rack holding three test tubes (one with a red liquid, one with a
  clear liquid, one empty), a lab notebook, a black Sharpie, and a squeeze
  wash bottle of ethanol.
requests:
  - text: "I need to label all these tubes before I forget which is which."
    kind: need
    targets: [marker-1]
  - text: "Something I can transfer a few drops with."
    kind: use
    targets: [pipette-1]
  - text: "Is anything empty? I need a clean vessel."
    kind: property
    targets: [cylinder-1, tube-3]
  - text: "A test tube without the red stuff in it."
    kind: negation
    targets: [tube-2, tube-3]
  - text: "Pass me the one with the blue solution, I need to swirl it."
    kind: reference
    targets: [flask-1]
  - text: "Hand me the Pyrex."
    kind: brand
    targets: [beaker-1]
  - text: "Goggles or gloves, I'm about to pour something nasty."
    kind: alternative
    targets: [goggles-1, box-1]
  - text: "Could you pass me the Bunsen burner?"
    kind: category
    targets: []
    why: There is no Bunsen burner on the bench.
objects:
  - id: beaker-1
    category: beaker
    brand: pyrex
    contents: distilled water
    material: glass
    position: [-0.45, 0.40, 0.06]
  - id: flask-1
    category: flask
    kind: erlenmeyer
    contents: blue solution
    position: [-0.30, 0.45, 0.08]
  - id: cylinder-1
    category: graduated cylinder
    state: empty
    position: [-0.18, 0.50, 0.12]
  - id: box-1
    category: box
    contents: nitrile gloves
    color: purple
    position: [0.45, 0.55, 0.06]
  - id: goggles-1
    category: safety goggles
    position: [0.40, 0.20, 0.03]
  - id: pipette-1
    category: pipette
    material: plastic
    position: [0.00, 0.15, 0.01]
  - id: rack-1
    category: test tube rack
    position: [0.15, 0.40, 0.05]
  - id: tube-1
    category: test tube
    contents: red liquid
    in: rack-1
    position: [0.11, 0.40, 0.08]
  - id: tube-2
    category: test tube
    contents: clear liquid
    in: rack-1
    position: [0.15, 0.40, 0.08]
  - id: tube-3
    category: test tube
    state: empty
    in: rack-1
    position: [0.19, 0.40, 0.08]
  - id: notebook-1
    category: notebook
    position: [-0.15, 0.15, 0.01]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [-0.05, 0.18, 0.01]
  - id: bottle-1
    category: wash bottle
    contents: ethanol
    position: [0.30, 0.35, 0.09]
