name: g13a-lab-bench
batch: "grounding-r13a"
description: >
  A lab bench with a beaker of distilled water, an Erlenmeyer flask of blue
  copper sulfate solution, an empty graduated cylinder, a glass pipette, a
  Bunsen burner, a box of nitrile gloves, a bottle of ethanol, a pair of
  safety goggles, a rack holding three capped test tubes of samples in a row,
  a black Sharpie and a box of Kimwipes.
requests:
  - text: "Grab me any piece of glassware."
    kind: category
    targets: [beaker-1, flask-1, cylinder-1, pipette-1, tube-1, tube-2, tube-3]
  - text: "Kimwipes, please."
    kind: brand
    targets: [box-2]
  - text: "Is there anything flammable here? Get it away from the burner."
    kind: property
    targets: [bottle-1]
  - text: "What can I label these tubes with?"
    kind: use
    targets: [marker-1]
  - text: "I really don't want this stuff touching my skin."
    kind: need
    targets: [box-1]
  - text: "A test tube, but not the leftmost one."
    kind: negation
    targets: [tube-2, tube-3]
  - text: "Hand me that blue stuff."
    kind: reference
    targets: [flask-1]
  - text: "An empty glass container."
    kind: combined
    targets: [cylinder-1]
objects:
  - id: beaker-1
    category: beaker
    contents: distilled water
    position: [-0.45, 0.4, 0.06]
  - id: flask-1
    category: flask
    kind: erlenmeyer
    contents: copper sulfate solution
    color: blue
    position: [-0.3, 0.45, 0.08]
  - id: cylinder-1
    category: graduated cylinder
    material: glass
    state: empty
    position: [-0.15, 0.5, 0.12]
  - id: pipette-1
    category: pipette
    material: glass
    position: [-0.05, 0.25, 0.01]
  - id: burner-1
    category: bunsen burner
    position: [0.1, 0.55, 0.07]
  - id: box-1
    category: box
    contents: nitrile gloves
    position: [0.45, 0.6, 0.06]
  - id: bottle-1
    category: bottle
    contents: ethanol
    position: [0.3, 0.55, 0.1]
  - id: goggles-1
    category: safety goggles
    position: [0.5, 0.25, 0.03]
  - id: rack-1
    category: test tube rack
    position: [0.2, 0.3, 0.04]
  - id: tube-1
    category: test tube
    contents: sample
    state: capped
    position: [0.16, 0.3, 0.07]
    in: rack-1
  - id: tube-2
    category: test tube
    contents: sample
    state: capped
    position: [0.2, 0.3, 0.07]
    in: rack-1
  - id: tube-3
    category: test tube
    contents: sample
    state: capped
    position: [0.24, 0.3, 0.07]
    in: rack-1
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [0.05, 0.15, 0.01]
  - id: box-2
    category: box
    brand: kimwipes
    contents: tissue wipes
    position: [-0.45, 0.15, 0.05]
