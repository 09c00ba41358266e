name: r8b-typos-shed
batch: "reading-r8b"
style: "typos"
description: >
  On the old table in the shed theres a hammmer, a box of nails (the big
  ones), a pair of secataurs with red handels, three flower pots stacked
  inside eachother, a bag of compost wich has riped open at the side, and my
  dads old radio that dosnt work anymore. Oh and a pair of glvoes, the lether
  ones, kind of mouldy now.
requests:
  - text: the secateurs
    targets: [secateurs-1]
  - text: a flower pot
    targets: [pot-1, pot-2, pot-3]
  - text: the nails
    targets: [box-1]
  - text: bring me the radio
    targets: [radio-1]
  - text: the gloves
    targets: [gloves-1]
  - text: the hammer
    targets: [hammer-1]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.4, 0.2, 0.02]
  - id: box-1
    category: box
    contents: nails
    kind: big nails
    position: [-0.2, 0.3, 0.03]
  - id: secateurs-1
    category: secateurs
    handles: red
    position: [0.0, 0.15, 0.01]
  - id: pot-1
    category: flower pot
    position: [0.2, 0.5, 0.06]
  - id: pot-2
    category: flower pot
    in: pot-1
    position: [0.2, 0.5, 0.07]
  - id: pot-3
    category: flower pot
    in: pot-2
    position: [0.2, 0.5, 0.08]
  - id: bag-1
    category: bag
    contents: compost
    state: ripped
    position: [0.45, 0.6, 0.12]
  - id: radio-1
    category: radio
    age: old
    state: broken
    position: [-0.3, 0.6, 0.08]
  - id: gloves-1
    category: gloves
    material: leather
    state: mouldy
    position: [0.35, 0.2, 0.01]
