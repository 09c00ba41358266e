name: g11b-workshop-bench
batch: "grounding-r11b"
description: >
  A workshop bench with a claw hammer, a red Phillips screwdriver and a yellow
  flathead screwdriver, a Stanley tape measure, a can of WD-40, a pair of
  needle-nose pliers, a glass jar of screws, a pair of leather work gloves, an
  Olfa utility knife, an open can of Monster energy drink, and a sheet of
  sandpaper.
requests:
  - text: "I need something to back out this slotted screw."
    kind: use
    targets: [screwdriver-2]
    why: "A slotted screw takes a flathead, not a Phillips."
  - text: "Which of these has a blade on it?"
    kind: property
    targets: [knife-1]
  - text: "The gate hinge squeals every single time I open it."
    kind: need
    targets: [can-1]
  - text: "Pass me the Stanley, I need to measure this board."
    kind: brand
    targets: [tape-1]
  - text: "The drink I cracked open earlier, where'd it go? Pass it over."
    kind: reference
    targets: [can-2]
  - text: "Hammer or pliers, whichever's closer. This nail's bent."
    kind: alternative
    targets: [hammer-1, pliers-1]
  - text: "The yellow screwdriver with the flat tip."
    kind: combined
    targets: [screwdriver-2]
  - text: "Is there anything to drink out here that isn't an energy drink?"
    kind: negation
    targets: []
    why: "The only drink on the bench is the Monster."
objects:
  - id: hammer-1
    category: hammer
    kind: claw
    position: [-0.45, 0.30, 0.02]
  - id: screwdriver-1
    category: screwdriver
    kind: phillips
    color: red
    position: [-0.25, 0.20, 0.01]
  - id: screwdriver-2
    category: screwdriver
    kind: flathead
    color: yellow
    position: [-0.20, 0.24, 0.01]
  - id: tape-1
    category: tape measure
    brand: "stanley"
    position: [0.00, 0.35, 0.03]
  - id: can-1
    category: can
    brand: "wd-40"
    contents: lubricant
    position: [0.20, 0.50, 0.09]
  - id: pliers-1
    category: pliers
    kind: needle-nose
    position: [-0.05, 0.18, 0.01]
  - id: jar-1
    category: jar
    contents: screws
    material: glass
    position: [0.35, 0.45, 0.05]
  - id: gloves-1
    category: gloves
    material: leather
    position: [0.45, 0.20, 0.02]
  - id: knife-1
    category: utility knife
    brand: "olfa"
    position: [0.10, 0.15, 0.01]
  - id: can-2
    category: can
    brand: "monster"
    contents: energy drink
    state: open
    position: [0.30, 0.25, 0.08]
  - id: sandpaper-1
    category: sandpaper
    position: [-0.35, 0.50, 0.00]
