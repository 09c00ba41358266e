name: g8b-camping-table
batch: "grounding-r8b"
description: >
  A camping table with a camp stove, a pot of boiling water sitting on the
  stove with its lid on, a lantern, a can of Heinz baked beans, a can of
  Campbell's soup, a can opener, a bag of Jet-Puffed marshmallows, a box of
  matches, a Nalgene bottle of water, a Leatherman multitool, an empty enamel
  mug and a roll of toilet paper.
requests:
  - text: "Heinz, please, I'm starving."
    kind: brand
    targets: [can-1]
  - text: "What can I get these beans open with?"
    kind: use
    targets: [opener-1, multitool-1]
    why: A Leatherman has a can opener on it too.
  - text: "Some tinned food, not the soup."
    kind: negation
    targets: [can-1]
  - text: "It's getting too dark to see what I'm doing."
    kind: need
    targets: [lantern-1]
  - text: "That pot, lid and all, pass it here."
    kind: reference
    targets: [pot-1]
  - text: "Something sweet for around the fire."
    kind: property
    targets: [bag-1]
  - text: "Matches or a lighter, whatever'll get this going."
    kind: alternative
    targets: [box-1]
    why: There is no lighter; the matches fit.
  - text: "A can of soup, the Heinz one."
    kind: combined
    targets: []
    why: The Heinz can is baked beans; the soup is Campbell's.
objects:
  - id: stove-1
    category: camp stove
    position: [-0.30, 0.35, 0.05]
  - id: pot-1
    category: pot
    contents: water
    state: boiling
    position: [-0.30, 0.35, 0.16]
    rests_on: stove-1
  - id: lid-1
    category: lid
    position: [-0.30, 0.35, 0.23]
    rests_on: pot-1
  - id: lantern-1
    category: lantern
    position: [0.45, 0.50, 0.12]
  - id: can-1
    category: can
    brand: heinz
    contents: baked beans
    position: [-0.05, 0.20, 0.06]
  - id: can-2
    category: can
    brand: campbell's
    contents: soup
    position: [0.03, 0.20, 0.06]
  - id: opener-1
    category: can opener
    position: [0.12, 0.10, 0.01]
  - id: bag-1
    category: bag
    brand: jet-puffed
    contents: marshmallows
    position: [0.25, 0.35, 0.06]
  - id: box-1
    category: box
    contents: matches
    position: [-0.15, 0.10, 0.01]
  - id: bottle-1
    category: bottle
    brand: nalgene
    contents: water
    position: [0.35, 0.20, 0.10]
  - id: multitool-1
    category: multitool
    brand: leatherman
    position: [0.20, 0.05, 0.01]
  - id: mug-1
    category: mug
    material: enamel
    state: empty
    position: [0.05, 0.40, 0.05]
  - id: paper-1
    category: toilet paper
    position: [0.55, 0.20, 0.05]
