name: r8b-operator-notes-lab
batch: "reading-r8b"
style: "operator-notes"
description: >
  Bench 3 inventory. Front edge, left to right: blue pipette; 250 ml beaker,
  empty; 500 ml beaker with water, about two thirds; pair of nitrile gloves,
  unused. Back: microscope far left, petri dishes stacked four high in the
  centre (lids on, agar in the bottom two only), sharps bin far right.
  Distance front row to back row approx. 40 cm.
requests:
  - text: the empty beaker
    targets: [beaker-1]
  - text: the beaker with water in it
    targets: [beaker-2]
  - text: the bigger beaker
    targets: [beaker-2]
  - text: a petri dish with agar
    targets: [petri-1, petri-2]
  - text: the top petri dish
    targets: [petri-4]
  - text: gloves
    targets: [gloves-1]
objects:
  - id: pipette-1
    category: pipette
    color: blue
    position: [-0.4, 0.1, 0.01]
  - id: beaker-1
    category: beaker
    capacity: "250 ml"
    size: 1
    state: empty
    position: [-0.15, 0.1, 0.045]
  - id: beaker-2
    category: beaker
    capacity: "500 ml"
    size: 2
    contents: water
    position: [0.1, 0.1, 0.06]
  - id: gloves-1
    category: gloves
    material: nitrile
    state: unused
    position: [0.38, 0.1, 0.01]
  - id: microscope-1
    category: microscope
    position: [-0.45, 0.5, 0.18]
  - id: petri-1
    category: petri dish
    contents: agar
    state: lid on
    position: [0.0, 0.5, 0.007]
  - id: petri-2
    category: petri dish
    contents: agar
    state: lid on
    rests_on: petri-1
    position: [0.0, 0.5, 0.021]
  - id: petri-3
    category: petri dish
    state: lid on
    rests_on: petri-2
    position: [0.0, 0.5, 0.035]
  - id: petri-4
    category: petri dish
    state: lid on
    rests_on: petri-3
    position: [0.0, 0.5, 0.049]
  - id: sharps-bin-1
    category: sharps bin
    position: [0.45, 0.5, 0.12]
