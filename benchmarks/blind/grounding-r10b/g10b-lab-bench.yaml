name: g10b-lab-bench
batch: "grounding-r10b"
description: >
  A lab bench with a beaker of distilled water, a beaker of blue copper
  sulfate solution, a flask of ethanol, a glass pipette, a rack holding two
  empty test tubes, a pair of safety goggles, a box of nitrile gloves, a black
  Sharpie, a lab notebook, a squeeze wash bottle of water, a glass thermometer
  and a lit Bunsen burner.
requests:
  - text: "I'm about to pour acid — I need to protect my eyes."
    kind: need
    targets: [goggles-1]
  - text: "Pass the Sharpie so I can label these."
    kind: brand
    targets: [marker-1]
  - text: "Anything flammable I should get away from the burner?"
    kind: property
    targets: [flask-1]
    why: ethanol is the flammable one.
  - text: "A beaker, but not the coloured one."
    kind: combined
    targets: [beaker-1]
  - text: "Something to transfer a few drops with."
    kind: use
    targets: [pipette-1]
  - text: "Those tubes in the rack — I need one of them."
    kind: reference
    targets: [tube-1, tube-2]
  - text: "The thermometer or the pipette, please — doesn't matter which."
    kind: alternative
    targets: [thermometer-1, pipette-1]
  - text: "I need some PPE before I start."
    kind: category
    targets: [goggles-1, box-1]
    why: the goggles and the gloves are protective equipment.
objects:
  - id: beaker-1
    category: beaker
    contents: distilled water
    position: [-0.40, 0.30, 0.06]
  - id: beaker-2
    category: beaker
    contents: copper sulfate solution
    color: blue
    position: [-0.30, 0.32, 0.06]
  - id: flask-1
    category: flask
    contents: ethanol
    position: [-0.15, 0.40, 0.09]
  - id: pipette-1
    category: pipette
    material: glass
    position: [0.00, 0.15, 0.005]
  - id: rack-1
    category: test tube rack
    position: [0.15, 0.40, 0.04]
  - id: tube-1
    category: test tube
    state: empty
    position: [0.13, 0.40, 0.07]
    in: rack-1
  - id: tube-2
    category: test tube
    state: empty
    position: [0.17, 0.40, 0.07]
    in: rack-1
  - id: goggles-1
    category: safety goggles
    position: [0.35, 0.10, 0.03]
  - id: box-1
    category: box
    contents: nitrile gloves
    position: [0.50, 0.35, 0.05]
  - id: marker-1
    category: marker
    brand: sharpie
    color: black
    position: [0.25, 0.15, 0.008]
  - id: notebook-1
    category: notebook
    kind: lab
    position: [0.30, 0.25, 0.01]
  - id: bottle-1
    category: wash bottle
    contents: water
    position: [-0.50, 0.50, 0.09]
  - id: thermometer-1
    category: thermometer
    material: glass
    position: [-0.05, 0.10, 0.005]
  - id: burner-1
    category: bunsen burner
    state: lit
    position: [0.00, 0.55, 0.08]
