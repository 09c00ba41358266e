name: r6a-operator-notes-lab-bench
batch: "reading-r6a"
style: "operator-notes"
description: >
  Lab bench 2, viewed from the front edge. Front row, left to right: 250 mL beaker (empty),
  100 mL graduated cylinder, wash bottle (distilled water). Far right front corner: box of
  nitrile gloves, open. Back left: test tube rack holding four test tubes; positions 1 and 2
  (leftmost) contain blue liquid, 3 and 4 are empty. Back right: hot plate, switched off, with a
  500 mL conical flask on it, clear liquid inside.
requests:
  - text: "the flask on the hot plate"
    targets: [flask-1]
  - text: "an empty test tube"
    targets: [tube-3, tube-4]
  - text: "one of the tubes with the blue liquid"
    targets: [tube-1, tube-2]
  - text: "the leftmost test tube"
    targets: [tube-1]
  - text: "the 250 ml beaker"
    targets: [beaker-1]
  - text: "bring the hot plate over"
    targets: [hotplate-1]
  - text: "gloves"
    targets: [box-1]
objects:
  - id: beaker-1
    category: beaker
    position: [-0.35, 0.15, 0.05]
    volume: 250 ml
    state: empty
  - id: cylinder-1
    category: graduated cylinder
    position: [-0.15, 0.15, 0.12]
    volume: 100 ml
  - id: bottle-1
    category: wash bottle
    position: [0.05, 0.15, 0.1]
    contents: distilled water
  - id: box-1
    category: box
    position: [0.5, 0.1, 0.05]
    contents: nitrile gloves
    state: open
  - id: rack-1
    category: test tube rack
    position: [-0.3, 0.6, 0.05]
  - id: tube-1
    category: test tube
    position: [-0.36, 0.6, 0.07]
    in: rack-1
    contents: blue liquid
  - id: tube-2
    category: test tube
    position: [-0.32, 0.6, 0.07]
    in: rack-1
    contents: blue liquid
  - id: tube-3
    category: test tube
    position: [-0.28, 0.6, 0.07]
    in: rack-1
    state: empty
  - id: tube-4
    category: test tube
    position: [-0.24, 0.6, 0.07]
    in: rack-1
    state: empty
  - id: hotplate-1
    category: hot plate
    position: [0.3, 0.6, 0.03]
    state: "off"
  - id: flask-1
    category: flask
    position: [0.3, 0.6, 0.13]
    rests_on: hotplate-1
    kind: conical
    volume: 500 ml
    contents: clear liquid
