name: "r3a-operator-notes-lab-bench"
style: "operator-notes"
batch: "reading-r3a"
description: >
  Bench 2, logged 09:40, positions from operator side. Front row at y≈0.25 m,
  left to right: 250 ml beaker (half full of water), 100 ml beaker (empty),
  graduated cylinder, plastic funnel. Back row at y≈0.60 m: test tube rack at
  x≈-0.30 holding three tubes - slot 1 (left) blue solution, slot 2 empty,
  slot 3 clear liquid; wash bottle at x≈+0.10; pipette lying flat at x≈+0.35,
  tip pointing right. Nothing else on the bench.
requests:
  - text: "the smaller beaker"
    targets: ["beaker-2"]
  - text: "give me the empty test tube"
    targets: ["tube-2"]
  - text: "the tube with the blue stuff in it"
    targets: ["tube-1"]
  - text: "whatever is at the right end of the front row"
    targets: ["funnel-1"]
objects:
  - id: "beaker-1"
    category: "beaker"
    position: [-0.35, 0.25, 0.06]
    size: 2
    state: "half full"
    contents: "water"
  - id: "beaker-2"
    category: "beaker"
    position: [-0.15, 0.25, 0.04]
    size: 1
    state: "empty"
  - id: "cylinder-1"
    category: "graduated cylinder"
    position: [0.05, 0.25, 0.10]
  - id: "funnel-1"
    category: "funnel"
    position: [0.25, 0.25, 0.04]
    material: "plastic"
  - id: "rack-1"
    category: "test tube rack"
    position: [-0.30, 0.60, 0.05]
  - id: "tube-1"
    category: "test tube"
    position: [-0.34, 0.60, 0.07]
    in: "rack-1"
    contents: "blue solution"
  - id: "tube-2"
    category: "test tube"
    position: [-0.30, 0.60, 0.07]
    in: "rack-1"
    state: "empty"
  - id: "tube-3"
    category: "test tube"
    position: [-0.26, 0.60, 0.07]
    in: "rack-1"
    contents: "clear liquid"
  - id: "bottle-1"
    category: "wash bottle"
    position: [0.10, 0.60, 0.09]
  - id: "pipette-1"
    category: "pipette"
    position: [0.35, 0.60, 0.01]
