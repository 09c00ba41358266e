name: g13a-camping-table
batch: "grounding-r13a"
description: >
  A folding camp table with a camping stove with a pot of water sitting on
  it, a Bic lighter, a box of matches, a Petzl headlamp, a red Swiss Army knife, a can of Heinz
  baked beans, a bag of marshmallows, a roll of toilet paper, a bottle of
  insect repellent, a full Nalgene water bottle and an empty tin mug.
requests:
  - text: "How am I meant to light this stove?"
    kind: use
    targets: [lighter-1, box-1]
  - text: "Pass me the Swiss Army knife."
    kind: brand
    targets: [knife-1]
  - text: "It's getting dark and I need both hands free."
    kind: need
    targets: [headlamp-1]
  - text: "Anything with a blade on it? This rope needs cutting."
    kind: property
    targets: [knife-1]
  - text: "What food have we got? Bring me some."
    kind: category
    targets: [can-1, bag-1]
  - text: "That can of beans — hand it over so I can get it open."
    kind: reference
    targets: [can-1]
  - text: "Some way to make fire that isn't the lighter."
    kind: negation
    targets: [box-1]
  - text: "An empty cup I can drink out of."
    kind: combined
    targets: [mug-1]
objects:
  - id: stove-1
    category: camping stove
    position: [-0.3, 0.5, 0.08]
  - id: lighter-1
    category: lighter
    brand: bic
    position: [-0.1, 0.2, 0.01]
  - id: box-1
    category: box
    contents: matches
    position: [-0.05, 0.22, 0.01]
  - id: pot-1
    category: pot
    contents: water
    position: [-0.3, 0.5, 0.22]
    rests_on: stove-1
  - id: headlamp-1
    category: headlamp
    brand: petzl
    position: [0.4, 0.6, 0.02]
  - id: knife-1
    category: pocket knife
    brand: swiss army
    color: red
    position: [0.1, 0.15, 0.01]
  - id: can-1
    category: can
    brand: heinz
    contents: baked beans
    position: [0.25, 0.35, 0.06]
  - id: bag-1
    category: bag
    contents: marshmallows
    position: [0.35, 0.4, 0.05]
  - id: roll-1
    category: toilet paper
    position: [0.5, 0.3, 0.05]
  - id: bottle-1
    category: bottle
    contents: insect repellent
    position: [0.55, 0.5, 0.08]
  - id: bottle-2
    category: water bottle
    brand: nalgene
    contents: water
    state: full
    position: [-0.5, 0.3, 0.1]
  - id: mug-1
    category: mug
    material: tin
    state: empty
    position: [-0.45, 0.15, 0.05]
