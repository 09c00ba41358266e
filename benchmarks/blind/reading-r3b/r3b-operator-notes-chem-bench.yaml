name: "r3b-operator-notes-chem-bench"
style: "operator-notes"
batch: "reading-r3b"
description: >
  Bench 3, workspace log 14:20. Front row, 20 cm from the front edge, left to
  right, approx. 15 cm apart: 250 ml glass beaker (empty); 100 ml glass beaker
  containing approx. 60 ml blue copper sulfate solution; 250 ml Erlenmeyer
  flask (empty). Back row, 50 cm from the front edge: white plastic test tube
  rack at far left holding 4 test tubes, slots 1 to 4 counted from the left:
  slots 1 and 2 clear liquid, slot 3 yellow liquid, slot 4 empty. Wash bottle
  of distilled water at back right, approx. 10 cm from the right edge. Nothing
  else on the bench.
requests:
  - text: "hand me the beaker with the blue solution"
    targets: ["beaker-2"]
  - text: "the larger beaker"
    targets: ["beaker-1"]
  - text: "the empty test tube"
    targets: ["tube-4"]
  - text: "a test tube with clear liquid in it"
    targets: ["tube-1", "tube-2"]
  - text: "the third tube from the left"
    targets: ["tube-3"]
objects:
  - id: "beaker-1"
    category: "beaker"
    position: [-0.15, 0.2, 0.05]
    size: 2
    material: "glass"
    state: "empty"
  - id: "beaker-2"
    category: "beaker"
    position: [0.0, 0.2, 0.035]
    size: 1
    material: "glass"
    contents: "copper sulfate solution"
    color: "blue"
  - id: "flask-1"
    category: "flask"
    position: [0.15, 0.2, 0.07]
    kind: "erlenmeyer"
    state: "empty"
  - id: "rack-1"
    category: "test tube rack"
    position: [-0.4, 0.5, 0.04]
    material: "plastic"
    color: "white"
  - id: "tube-1"
    category: "test tube"
    position: [-0.46, 0.5, 0.06]
    in: "rack-1"
    contents: "clear liquid"
  - id: "tube-2"
    category: "test tube"
    position: [-0.42, 0.5, 0.06]
    in: "rack-1"
    contents: "clear liquid"
  - id: "tube-3"
    category: "test tube"
    position: [-0.38, 0.5, 0.06]
    in: "rack-1"
    contents: "yellow liquid"
  - id: "tube-4"
    category: "test tube"
    position: [-0.34, 0.5, 0.06]
    in: "rack-1"
    state: "empty"
  - id: "bottle-1"
    category: "wash bottle"
    position: [0.5, 0.5, 0.08]
    contents: "distilled water"
