name: g13b-lab-bench
batch: "grounding-r13b"
description: >
  A lab bench holds a beaker of distilled water, an Erlenmeyer flask of blue
  copper sulfate solution, an empty graduated cylinder, a plastic pipette, a
  Bunsen burner, a box of Kimwipes, a pair of nitrile gloves, safety goggles,
  a Sharpie, a lab notebook, and a test tube rack with three test tubes in it;
  from left to right they hold a red solution, a clear solution and a yellow
  solution.
requests:
  - text: "Which one's the blue solution? Pass it to me."
    kind: property
    targets: [flask-1]
  - text: "I need to label these tubes."
    kind: use
    targets: [marker-1]
  - text: "Oops, I just splashed some on the bench."
    kind: need
    targets: [box-1]
  - text: "A test tube, just not the clear one."
    kind: negation
    targets: [tube-1, tube-3]
  - text: "Hand me some glassware."
    kind: category
    targets: [beaker-1, flask-1, cylinder-1, tube-1, tube-2, tube-3]
    why: "The pipette is plastic; the rest is ordinary lab glassware."
  - text: "Something empty I can measure a volume with."
    kind: combined
    targets: [cylinder-1]
    why: "Only the cylinder is said to be empty."
  - text: "That tube at the far left of the rack."
    kind: reference
    targets: [tube-1]
  - text: "Gloves or goggles, I need to gear up first."
    kind: alternative
    targets: [gloves-1, goggles-1]
objects:
  - id: beaker-1
    category: beaker
    contents: distilled water
    position: [-0.45, 0.30, 0.06]
  - id: flask-1
    category: flask
    kind: erlenmeyer
    contents: copper sulfate solution
    color: blue
    position: [-0.32, 0.35, 0.08]
  - id: cylinder-1
    category: graduated cylinder
    state: empty
    position: [-0.20, 0.40, 0.12]
  - id: pipette-1
    category: pipette
    material: plastic
    position: [-0.10, 0.12, 0.01]
  - id: burner-1
    category: bunsen burner
    position: [0.05, 0.45, 0.07]
  - id: box-1
    category: box
    brand: kimwipes
    contents: wipes
    position: [0.20, 0.30, 0.05]
  - id: gloves-1
    category: gloves
    material: nitrile
    position: [0.30, 0.10, 0.01]
  - id: goggles-1
    category: safety goggles
    position: [0.42, 0.12, 0.03]
  - id: rack-1
    category: test tube rack
    position: [0.25, 0.55, 0.05]
  - id: tube-1
    category: test tube
    contents: red solution
    color: red
    position: [0.21, 0.55, 0.08]
    in: rack-1
  - id: tube-2
    category: test tube
    contents: clear solution
    color: clear
    position: [0.25, 0.55, 0.08]
    in: rack-1
  - id: tube-3
    category: test tube
    contents: yellow solution
    color: yellow
    position: [0.29, 0.55, 0.08]
    in: rack-1
  - id: marker-1
    category: marker
    brand: sharpie
    position: [0.45, 0.35, 0.01]
  - id: notebook-1
    category: notebook
    kind: lab notebook
    position: [0.55, 0.25, 0.01]
