name: g11a-camping-table
batch: "grounding-r11a"
description: >
  A folding camping table at the campsite: a camp stove with a dented pot of
  boiling water on it, a box of matches, a lighter, a headlamp, a can of
  Bush's baked beans for dinner, a can opener, a Swiss Army knife, a bag of
  marshmallows, a roll of toilet paper, a Nalgene bottle of water, and a can
  of Off! insect repellent.
requests:
  - text: "What can I open the beans with?"
    kind: use
    targets: [opener-1, knife-1]
    why: A Swiss Army knife has a can opener on it, so a camper would take either.
  - text: "Nature calls. I'm heading off into the trees."
    kind: need
    targets: [toilet-paper-1]
  - text: "The matches or the lighter, I have to get the fire going."
    kind: alternative
    targets: [matches-1, lighter-1]
  - text: "Careful, which one's scalding?"
    kind: property
    targets: [pot-1]
  - text: "Anything to eat that isn't beans?"
    kind: negation
    targets: [bag-1]
  - text: "That can, the one we're having for dinner, pass it here."
    kind: reference
    targets: [can-1]
  - text: "Hand me the Nalgene."
    kind: brand
    targets: [bottle-1]
  - text: "A light I can wear on my head for the walk back."
    kind: combined
    targets: [headlamp-1]
objects:
  - id: stove-1
    category: camp stove
    position: [-0.35, 0.45, 0.06]
  - id: pot-1
    category: pot
    contents: "boiling water"
    state: "dented"
    rests_on: stove-1
    position: [-0.35, 0.45, 0.18]
  - id: matches-1
    category: matchbox
    position: [-0.15, 0.25, 0.01]
  - id: lighter-1
    category: lighter
    position: [-0.08, 0.22, 0.01]
  - id: headlamp-1
    category: headlamp
    position: [0.05, 0.30, 0.02]
  - id: can-1
    category: can
    brand: "bush's"
    contents: "baked beans"
    position: [0.15, 0.40, 0.06]
  - id: opener-1
    category: can opener
    position: [0.22, 0.25, 0.01]
  - id: knife-1
    category: pocket knife
    brand: "swiss army"
    position: [0.30, 0.20, 0.01]
  - id: bag-1
    category: bag
    contents: "marshmallows"
    position: [0.38, 0.45, 0.05]
  - id: toilet-paper-1
    category: toilet paper roll
    position: [0.50, 0.55, 0.06]
  - id: bottle-1
    category: water bottle
    brand: "nalgene"
    contents: "water"
    position: [0.00, 0.55, 0.11]
  - id: can-2
    category: spray can
    brand: "off!"
    contents: "insect repellent"
    position: [0.50, 0.30, 0.08]
