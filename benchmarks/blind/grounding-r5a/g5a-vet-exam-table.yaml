name: g5a-vet-exam-table
batch: "grounding-r5a"
description: >
  On the vet's exam table there is a stethoscope, a box of latex gloves, a jar
  of Milk-Bone dog treats, a nail trimmer, a capped syringe, a bottle of ear
  cleaner, a roll of purple vet wrap, a slicker brush, a muzzle, a pump bottle
  of Purell hand sanitizer, a clipboard with the patient form, and a pen.
requests:
  - text: "He won't hold still and he keeps snapping at me."
    kind: need
    targets: [muzzle-1]
  - text: "Pass the Purell, my hands are gross."
    kind: brand
    targets: [bottle-2]
  - text: "Give this good boy a treat, would you?"
    kind: category
    targets: [jar-1]
  - text: "Hand me whatever's purple."
    kind: property
    targets: [wrap-1]
  - text: "A bottle, not the sanitizer."
    kind: negation
    targets: [bottle-1]
  - text: "The brush or the treats, she's getting restless."
    kind: alternative
    targets: [brush-1, jar-1]
  - text: "I just wrote his weight on that, give it back."
    kind: reference
    targets: [clipboard-1]
  - text: "I need something to take her temperature."
    kind: use
    targets: []
    why: There is no thermometer on the table; a stethoscope does not measure temperature.
objects:
  - id: stethoscope-1
    category: stethoscope
    position: [-0.45, 0.35, 0.02]
  - id: gloves-1
    category: box
    contents: latex gloves
    position: [-0.35, 0.55, 0.06]
  - id: jar-1
    category: jar
    brand: milk-bone
    contents: dog treats
    position: [-0.20, 0.50, 0.08]
  - id: trimmer-1
    category: nail trimmer
    position: [-0.10, 0.20, 0.01]
  - id: syringe-1
    category: syringe
    state: capped
    position: [0.00, 0.25, 0.01]
  - id: bottle-1
    category: bottle
    contents: ear cleaner
    position: [0.10, 0.50, 0.08]
  - id: wrap-1
    category: vet wrap
    color: purple
    position: [0.20, 0.30, 0.04]
  - id: brush-1
    category: brush
    kind: slicker brush
    position: [0.30, 0.20, 0.02]
  - id: muzzle-1
    category: muzzle
    position: [0.40, 0.35, 0.03]
  - id: bottle-2
    category: bottle
    brand: purell
    contents: hand sanitizer
    position: [0.48, 0.55, 0.10]
  - id: clipboard-1
    category: clipboard
    position: [0.15, 0.12, 0.01]
  - id: pen-1
    category: pen
    position: [0.25, 0.10, 0.01]
