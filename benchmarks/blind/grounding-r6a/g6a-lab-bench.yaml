name: g6a-lab-bench
batch: "grounding-r6a"
description: >
  A lab bench with a beaker of distilled water, a beaker of blue copper
  sulfate solution, an empty Erlenmeyer flask, a pipette, a test tube rack
  holding three test tubes (one with a red liquid, one with a clear liquid,
  one empty), safety goggles, a box of nitrile gloves, a squeeze bottle of
  ethanol, a Bunsen burner, a lab notebook and a fine-tip Sharpie.
requests:
  - text: Is there anything flammable on the bench?
    kind: property
    targets: [bottle-1]
    why: Ethanol is flammable; the solutions are water-based.
  - text: Can you find me a way to weigh out five grams of salt?
    kind: use
    targets: []
    why: There is no scale or balance on the bench.
  - text: A test tube that isn't empty.
    kind: negation
    targets: [tube-1, tube-2]
  - text: That blue stuff, pass it over.
    kind: reference
    targets: [beaker-2]
  - text: The Sharpie, I need to label these.
    kind: brand
    targets: [marker-1]
  - text: I'm about to handle the acid and my hands are bare.
    kind: need
    targets: [box-1]
  - text: Empty glassware, but not a test tube.
    kind: combined
    targets: [flask-1]
  - text: Goggles or gloves, I'll take either for now.
    kind: alternative
    targets: [goggles-1, box-1]
objects:
  - id: beaker-1
    category: beaker
    contents: distilled water
    position: [-0.45, 0.35, 0.05]
  - id: beaker-2
    category: beaker
    contents: copper sulfate solution
    color: blue
    position: [-0.35, 0.35, 0.05]
  - id: flask-1
    category: flask
    kind: erlenmeyer
    state: empty
    position: [-0.2, 0.4, 0.07]
  - id: pipette-1
    category: pipette
    position: [-0.1, 0.2, 0.005]
  - id: rack-1
    category: test tube rack
    position: [0.05, 0.45, 0.04]
  - id: tube-1
    category: test tube
    contents: red liquid
    position: [0.02, 0.45, 0.07]
    in: rack-1
  - id: tube-2
    category: test tube
    contents: clear liquid
    position: [0.05, 0.45, 0.07]
    in: rack-1
  - id: tube-3
    category: test tube
    state: empty
    position: [0.08, 0.45, 0.07]
    in: rack-1
  - id: goggles-1
    category: safety goggles
    position: [0.2, 0.15, 0.03]
  - id: box-1
    category: box
    contents: nitrile gloves
    position: [0.35, 0.5, 0.05]
  - id: bottle-1
    category: squeeze bottle
    contents: ethanol
    position: [0.3, 0.3, 0.08]
  - id: burner-1
    category: bunsen burner
    position: [0.45, 0.45, 0.07]
  - id: notebook-1
    category: notebook
    kind: lab notebook
    position: [0.5, 0.15, 0.01]
  - id: marker-1
    category: marker
    brand: sharpie
    kind: fine-tip
    position: [0.42, 0.12, 0.007]
