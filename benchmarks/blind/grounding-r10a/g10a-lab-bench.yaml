name: g10a-lab-bench
batch: "grounding-r10a"
description: >
  On the lab bench: a beaker of distilled water, a flask of blue copper
  sulfate solution, an empty graduated cylinder that was just rinsed out, a
  pipette, a box of nitrile gloves, a pair of safety goggles, a Bunsen burner,
  a pH meter, a plastic wash bottle of ethanol, a Sharpie for labelling, and a
  rack holding two empty test tubes.
requests:
  - text: I'm about to pour the acid and I need to protect my eyes.
    kind: need
    targets: [goggles-1]
  - text: I need something to heat this sample over.
    kind: use
    targets: [burner-1]
  - text: The blue one, please.
    kind: property
    targets: [flask-1]
  - text: Grab me a test tube.
    kind: category
    targets: [tube-1, tube-2]
  - text: Any glassware that isn't empty.
    kind: negation
    targets: [beaker-1, flask-1]
    why: the cylinder and test tubes are empty and the wash bottle is plastic
  - text: Something to measure a volume precisely, not the beaker.
    kind: combined
    targets: [cylinder-1, pipette-1]
  - text: Pass me what I just rinsed out.
    kind: reference
    targets: [cylinder-1]
  - text: A funnel or a stirring rod, if there's one about.
    kind: alternative
    targets: []
    why: there is neither a funnel nor a stirring rod on the bench
objects:
  - id: beaker-1
    category: beaker
    material: glass
    contents: distilled water
    position: [-0.45, 0.35, 0.05]
  - id: flask-1
    category: flask
    material: glass
    contents: copper sulfate solution
    color: blue
    position: [-0.35, 0.40, 0.08]
  - id: cylinder-1
    category: graduated cylinder
    material: glass
    state: empty
    position: [-0.25, 0.45, 0.12]
  - id: pipette-1
    category: pipette
    position: [-0.15, 0.18, 0.01]
  - id: box-1
    category: box
    contents: nitrile gloves
    position: [0.00, 0.55, 0.05]
  - id: goggles-1
    category: safety goggles
    position: [0.08, 0.20, 0.03]
  - id: burner-1
    category: bunsen burner
    position: [0.20, 0.45, 0.07]
  - id: meter-1
    category: ph meter
    position: [0.30, 0.20, 0.02]
  - id: bottle-1
    category: wash bottle
    material: plastic
    contents: ethanol
    position: [0.38, 0.40, 0.09]
  - id: marker-1
    category: marker
    brand: sharpie
    position: [0.42, 0.15, 0.01]
  - id: rack-1
    category: test tube rack
    position: [0.52, 0.35, 0.04]
  - id: tube-1
    category: test tube
    material: glass
    state: empty
    in: rack-1
    position: [0.50, 0.35, 0.07]
  - id: tube-2
    category: test tube
    material: glass
    state: empty
    in: rack-1
    position: [0.54, 0.35, 0.07]
