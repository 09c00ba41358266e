name: g14a-lab-bench
batch: "grounding-r14a"
description: >
  On the lab bench there is a large beaker of blue solution, a small empty
  beaker, an Erlenmeyer flask of clear liquid, a pipette, a box of purple
  nitrile gloves and a pair of safety goggles. There is a bottle of ethanol, a
  wash bottle of distilled water, a Bunsen burner, a test tube rack holding two
  test tubes, a Sharpie and a box of Kimwipes.
requests:
  - text: "Hand me a Kimwipe, would you?"
    kind: brand
    targets: [box-2]
  - text: "Something to transfer just a few drops"
    kind: use
    targets: [pipette-1]
  - text: "I don't want this stuff touching my skin."
    kind: need
    targets: [box-1]
  - text: "The bigger beaker, the one that has something in it"
    kind: combined
    targets: [beaker-1]
  - text: "Any bottle except the wash bottle"
    kind: negation
    targets: [bottle-1]
  - text: "Which of these is flammable?"
    kind: property
    targets: [bottle-1]
  - text: "Grab me one of the tubes out of the rack."
    kind: reference
    targets: [tube-1, tube-2]
  - text: "I need a piece of glassware."
    kind: category
    targets: [beaker-1, beaker-2, flask-1, tube-1, tube-2, pipette-1]
    why: beakers, flasks, test tubes and pipettes all count as lab glassware
objects:
  - id: beaker-1
    category: beaker
    contents: blue solution
    size: 2
    position: [-0.40, 0.35, 0.07]
  - id: beaker-2
    category: beaker
    state: empty
    size: 1
    position: [-0.30, 0.30, 0.04]
  - id: flask-1
    category: flask
    kind: erlenmeyer
    contents: clear liquid
    position: [-0.20, 0.40, 0.09]
  - id: pipette-1
    category: pipette
    position: [-0.10, 0.15, 0.01]
  - id: box-1
    category: box
    contents: nitrile gloves
    color: purple
    position: [0.00, 0.55, 0.06]
  - id: goggles-1
    category: goggles
    kind: safety
    position: [0.10, 0.20, 0.03]
  - id: bottle-1
    category: bottle
    contents: ethanol
    position: [0.18, 0.45, 0.10]
  - id: bottle-2
    category: wash bottle
    contents: distilled water
    position: [0.25, 0.40, 0.09]
  - id: burner-1
    category: bunsen burner
    position: [0.35, 0.35, 0.07]
  - id: rack-1
    category: test tube rack
    position: [0.42, 0.20, 0.04]
  - id: tube-1
    category: test tube
    position: [0.40, 0.20, 0.07]
    in: rack-1
  - id: tube-2
    category: test tube
    position: [0.44, 0.20, 0.07]
    in: rack-1
  - id: marker-1
    category: marker
    brand: sharpie
    position: [-0.05, 0.08, 0.01]
  - id: box-2
    category: box
    brand: kimwipes
    contents: tissues
    position: [0.45, 0.55, 0.05]
