name: r14b-operator-notes-lab-bench
batch: "reading-r14b"
style: "operator-notes"
description: >-
  Bench 2, viewed from operator side. Front row, L to R: 250 ml beaker (empty),
  100 ml beaker (approx. half full, clear liquid), glass pipette. Centre: hot
  plate, switched off. Back left: rack with 4 test tubes, tubes 1 and 3 (counting
  from left) stoppered, 2 and 4 open. Back right: wash bottle labelled ETHANOL;
  box of nitrile gloves immediately left of it. Safety goggles resting on top of
  the glove box. Nothing else on the bench.
requests:
  - text: the larger beaker
    targets: [beaker-1]
  - text: a test tube with a stopper in it
    targets: [tube-1, tube-3]
  - text: one of the open test tubes
    targets: [tube-2, tube-4]
  - text: the ethanol
    targets: [wash-bottle-1]
  - text: box of gloves please
    targets: [box-1]
  - text: the goggles
    targets: [goggles-1]
  - text: bring me the thermometer
    targets: []
objects:
  - id: beaker-1
    category: beaker
    position: [-0.30, 0.15, 0.06]
    volume: "250 ml"
    size: 2
    state: empty
  - id: beaker-2
    category: beaker
    position: [-0.10, 0.15, 0.04]
    volume: "100 ml"
    size: 1
    state: half full
    contents: clear liquid
  - id: pipette-1
    category: pipette
    position: [0.10, 0.15, 0.01]
    material: glass
  - id: hot-plate-1
    category: hot plate
    position: [0.00, 0.40, 0.04]
    state: "off"
  - id: rack-1
    category: test tube rack
    position: [-0.35, 0.65, 0.04]
  - id: tube-1
    category: test tube
    position: [-0.41, 0.65, 0.07]
    in: rack-1
    state: stoppered
  - id: tube-2
    category: test tube
    position: [-0.37, 0.65, 0.07]
    in: rack-1
    state: open
  - id: tube-3
    category: test tube
    position: [-0.33, 0.65, 0.07]
    in: rack-1
    state: stoppered
  - id: tube-4
    category: test tube
    position: [-0.29, 0.65, 0.07]
    in: rack-1
    state: open
  - id: wash-bottle-1
    category: wash bottle
    position: [0.45, 0.65, 0.09]
    label: ethanol
  - id: box-1
    category: box
    position: [0.30, 0.65, 0.05]
    contents: nitrile gloves
  - id: goggles-1
    category: safety goggles
    position: [0.30, 0.65, 0.12]
    rests_on: box-1
