name: g12a-lab-bench
batch: "grounding-r12a"
description: >
  A lab bench: a 250 ml beaker of distilled water, an empty 100 ml beaker, an
  Erlenmeyer flask of ethanol, a bottle of hydrochloric acid, a plastic
  pipette, a test tube rack holding a test tube of blue solution and an empty
  test tube, a pair of safety goggles, a box of latex gloves, a Bunsen burner
  that is turned off, a lab notebook and a black Sharpie.
requests:
  - text: "hand me a beaker, any size"
    kind: category
    targets: [beaker-1, beaker-2]
  - text: "got a Sharpie? I need to label this sample"
    kind: brand
    targets: [sharpie-1]
  - text: "the beaker that doesn't have anything in it"
    kind: negation
    targets: [beaker-2]
  - text: "that tube with the blue stuff in it, carefully"
    kind: reference
    targets: [tube-1]
  - text: "I need something to move just a few drops across"
    kind: use
    targets: [pipette-1]
  - text: "anything corrosive needs to go in the fume hood, what is it?"
    kind: property
    targets: [acid-1]
  - text: "the ethanol or the water, whichever's nearer"
    kind: alternative
    targets: [flask-1, beaker-1]
  - text: "an empty glass container that isn't a beaker"
    kind: combined
    targets: [tube-2]
objects:
  - id: beaker-1
    category: beaker
    contents: distilled water
    size: 250
    position: [-0.40, 0.35, 0.06]
  - id: beaker-2
    category: beaker
    state: empty
    size: 100
    position: [-0.30, 0.30, 0.04]
  - id: flask-1
    category: flask
    kind: erlenmeyer
    contents: ethanol
    position: [-0.15, 0.45, 0.08]
  - id: acid-1
    category: bottle
    contents: hydrochloric acid
    position: [0.00, 0.60, 0.10]
  - id: pipette-1
    category: pipette
    material: plastic
    position: [0.05, 0.15, 0.005]
  - id: rack-1
    category: test tube rack
    position: [0.25, 0.40, 0.05]
  - id: tube-1
    category: test tube
    contents: blue solution
    color: blue
    in: rack-1
    position: [0.22, 0.40, 0.07]
  - id: tube-2
    category: test tube
    state: empty
    in: rack-1
    position: [0.28, 0.40, 0.07]
  - id: goggles-1
    category: safety goggles
    position: [0.45, 0.20, 0.03]
  - id: gloves-1
    category: box
    contents: latex gloves
    position: [0.55, 0.45, 0.05]
  - id: burner-1
    category: bunsen burner
    state: "off"
    position: [-0.50, 0.60, 0.07]
  - id: notebook-1
    category: notebook
    kind: lab notebook
    position: [0.20, 0.10, 0.01]
  - id: sharpie-1
    category: marker
    brand: sharpie
    color: black
    position: [0.32, 0.12, 0.01]
