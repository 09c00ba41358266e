name: r13a-operator-notes-lab
batch: "reading-r13a"
style: "operator-notes"
description: >
  Lab bench B2, viewed from stool side. Back left: hotplate, switched off. On
  hotplate: 1x glass beaker, 250 mL, empty. Front left: 1x wash bottle, white,
  labelled ethanol. Centre: tube rack containing 2 tubes, both capped. Back
  right: microscope. Front right: notebook, closed, with 1 pen lying on it.
  Between microscope and notebook: 2 petri dishes, stacked. Far right edge: box
  of nitrile gloves, size M, lid open.
requests:
  - text: "the beaker"
    targets: [beaker-1]
  - text: "a petri dish"
    targets: [petri-dish-1, petri-dish-2]
  - text: "bring me the top petri dish"
    targets: [petri-dish-2]
  - text: "the notebook"
    targets: [notebook-1]
  - text: "the ethanol bottle"
    targets: [bottle-1]
  - text: "one of the test tubes"
    targets: [tube-1, tube-2]
  - text: "gloves"
    targets: [box-1]
objects:
  - id: hotplate-1
    category: hotplate
    position: [-0.40, 0.55, 0.04]
    state: "off"
  - id: beaker-1
    category: beaker
    position: [-0.40, 0.55, 0.12]
    rests_on: hotplate-1
    material: glass
    volume: 250 mL
    state: empty
  - id: bottle-1
    category: wash bottle
    position: [-0.35, 0.18, 0.09]
    color: white
    contents: ethanol
  - id: rack-1
    category: tube rack
    position: [0.00, 0.35, 0.05]
  - id: tube-1
    category: test tube
    position: [-0.02, 0.35, 0.07]
    in: rack-1
    state: capped
  - id: tube-2
    category: test tube
    position: [0.02, 0.35, 0.07]
    in: rack-1
    state: capped
  - id: microscope-1
    category: microscope
    position: [0.35, 0.60, 0.18]
  - id: notebook-1
    category: notebook
    position: [0.35, 0.18, 0.01]
    state: closed
  - id: pen-1
    category: pen
    position: [0.35, 0.18, 0.025]
    rests_on: notebook-1
  - id: petri-dish-1
    category: petri dish
    position: [0.35, 0.40, 0.007]
  - id: petri-dish-2
    category: petri dish
    position: [0.35, 0.40, 0.021]
    rests_on: petri-dish-1
  - id: box-1
    category: box
    position: [0.58, 0.35, 0.05]
    contents: nitrile gloves
    glove_size: M
    state: open
