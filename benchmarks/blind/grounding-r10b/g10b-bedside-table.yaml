name: g10b-bedside-table
batch: "grounding-r10b"
description: >
  A bedside table with a glass of water, a lamp that is switched on, a
  paperback novel, an iPhone that is ringing, a phone charger, a pair of
  reading glasses, a bottle of Tylenol, a ChapStick, a box of Kleenex, an
  alarm clock, a sleep mask and a pair of foam earplugs.
requests:
  - text: "My head is pounding."
    kind: need
    targets: [bottle-1]
    why: the Tylenol is the painkiller.
  - text: "Chuck me the ChapStick?"
    kind: brand
    targets: [lipbalm-1]
  - text: "Something to block out the light so I can sleep."
    kind: use
    targets: [mask-1]
  - text: "Ugh, it's ringing again — hand it here."
    kind: reference
    targets: [phone-1]
    why: the phone is the thing ringing.
  - text: "Earplugs or the eye mask, either one'll help."
    kind: alternative
    targets: [earplugs-1, mask-1]
  - text: "Could I get a tissue?"
    kind: category
    targets: [box-1]
  - text: "Something to help me sleep that isn't the mask."
    kind: combined
    targets: [earplugs-1]
    why: the earplugs are the only other sleep aid.
  - text: "Hand me whatever's switched on, I'll turn it off."
    kind: property
    targets: [lamp-1, phone-1]
    why: the lamp is on, and the ringing phone is on too.
objects:
  - id: glass-1
    category: glass
    contents: water
    position: [-0.15, 0.10, 0.06]
  - id: lamp-1
    category: lamp
    state: "on"
    position: [-0.20, 0.30, 0.20]
  - id: book-1
    category: book
    kind: paperback
    position: [0.05, 0.20, 0.015]
  - id: phone-1
    category: phone
    brand: iphone
    state: ringing
    position: [0.15, 0.10, 0.005]
  - id: charger-1
    category: charger
    position: [0.20, 0.30, 0.01]
  - id: glasses-1
    category: glasses
    kind: reading
    position: [0.00, 0.05, 0.015]
  - id: bottle-1
    category: bottle
    brand: tylenol
    contents: painkillers
    position: [0.05, 0.32, 0.05]
  - id: lipbalm-1
    category: lip balm
    brand: chapstick
    position: [0.12, 0.25, 0.01]
  - id: box-1
    category: box
    brand: kleenex
    contents: tissues
    position: [-0.10, 0.35, 0.06]
  - id: clock-1
    category: alarm clock
    position: [0.20, 0.40, 0.05]
  - id: mask-1
    category: sleep mask
    position: [-0.05, 0.15, 0.005]
  - id: earplugs-1
    category: earplugs
    material: foam
    position: [0.25, 0.15, 0.005]
