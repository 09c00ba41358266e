name: g4a-lab-bench
batch: "grounding-r4a"
description: >
  A lab bench with a beaker of distilled water, a flask of blue copper sulfate
  solution, an empty graduated cylinder, a box of nitrile gloves, a pair of
  safety goggles, a pipette, a rack holding three test tubes, a Bunsen burner,
  a squeeze bottle of ethanol, a Sharpie and a lab notebook.
requests:
  - text: I have to label these tubes before I forget which is which
    kind: need
    targets: [marker-1]
  - text: something I can measure out exactly fifty millilitres with
    kind: use
    targets: [cylinder-1]
    why: the graduated cylinder is the accurate choice at that volume; a beaker is too rough and a pipette too small
  - text: which one's flammable? I'll move it away from the burner
    kind: property
    targets: [bottle-1]
  - text: a liquid that isn't water
    kind: negation
    targets: [flask-1, bottle-1]
  - text: those test tubes in the rack, I need one
    kind: reference
    targets: [tube-1, tube-2, tube-3]
  - text: some PPE please, before I start
    kind: category
    targets: [box-1, goggles-1]
  - text: a lighter or a striker, I need to get the burner going
    kind: alternative
    targets: []
    why: there is nothing on the bench to light the burner with
  - text: an empty container I can pour the solution into
    kind: combined
    targets: [cylinder-1]
    why: only the graduated cylinder is described as empty
objects:
  - id: beaker-1
    category: beaker
    contents: distilled water
    position: [-0.45, 0.30, 0.06]
  - id: flask-1
    category: flask
    contents: copper sulfate solution
    color: blue
    position: [-0.32, 0.35, 0.09]
  - id: cylinder-1
    category: graduated cylinder
    state: empty
    position: [-0.20, 0.40, 0.12]
  - id: box-1
    category: box
    contents: nitrile gloves
    position: [0.50, 0.50, 0.06]
  - id: goggles-1
    category: safety goggles
    position: [0.40, 0.12, 0.03]
  - id: pipette-1
    category: pipette
    position: [-0.10, 0.15, 0.01]
  - id: rack-1
    category: test tube rack
    position: [0.05, 0.40, 0.05]
  - id: tube-1
    category: test tube
    in: rack-1
    position: [0.01, 0.40, 0.08]
  - id: tube-2
    category: test tube
    in: rack-1
    position: [0.05, 0.40, 0.08]
  - id: tube-3
    category: test tube
    in: rack-1
    position: [0.09, 0.40, 0.08]
  - id: burner-1
    category: bunsen burner
    position: [0.20, 0.45, 0.08]
  - id: bottle-1
    category: squeeze bottle
    contents: ethanol
    position: [0.30, 0.30, 0.08]
  - id: marker-1
    category: marker
    brand: sharpie
    position: [0.15, 0.10, 0.01]
  - id: notebook-1
    category: notebook
    position: [0.30, 0.10, 0.01]
