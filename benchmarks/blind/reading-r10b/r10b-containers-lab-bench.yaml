name: r10b-containers-lab-bench
batch: "reading-r10b"
style: "containers"
description: >
  Lab bench: an ice bucket with four sample tubes sunk in the ice, labelled A
  to D. A glass beaker of distilled water. A petri dish with its lid on. A
  cardboard box, and inside it a smaller box of pipette tips. Squeeze bottle
  of ethanol at the edge.
requests:
  - text: tube B
    targets: [tube-2]
  - text: a sample tube
    targets: [tube-1, tube-2, tube-3, tube-4]
  - text: the petri dish
    targets: [dish-1]
  - text: I need pipette tips
    targets: [box-2]
  - text: the distilled water
    targets: [beaker-1]
  - text: the ethanol
    targets: [bottle-1]
objects:
  - id: bucket-1
    category: ice bucket
    position: [-0.3, 0.5, 0.08]
    contents: ice
  - id: tube-1
    category: sample tube
    position: [-0.33, 0.48, 0.1]
    in: bucket-1
    label: a
  - id: tube-2
    category: sample tube
    position: [-0.3, 0.48, 0.1]
    in: bucket-1
    label: b
  - id: tube-3
    category: sample tube
    position: [-0.27, 0.48, 0.1]
    in: bucket-1
    label: c
  - id: tube-4
    category: sample tube
    position: [-0.3, 0.52, 0.1]
    in: bucket-1
    label: d
  - id: beaker-1
    category: beaker
    position: [0.0, 0.4, 0.06]
    material: glass
    contents: distilled water
  - id: dish-1
    category: petri dish
    position: [0.2, 0.25, 0.007]
  - id: lid-1
    category: lid
    position: [0.2, 0.25, 0.016]
    rests_on: dish-1
  - id: box-1
    category: box
    position: [0.3, 0.6, 0.08]
    material: cardboard
  - id: box-2
    category: box
    position: [0.3, 0.6, 0.05]
    in: box-1
    contents: pipette tips
    size: small
  - id: bottle-1
    category: squeeze bottle
    position: [0.45, 0.1, 0.09]
    contents: ethanol
