name: g7b-camping-table
batch: "grounding-r7b"
description: >
  A folding table at a campsite. A camp stove holds a pot of chili. There is
  also a lantern, a headlamp, a Swiss Army knife, a box of matches, a bag of
  Jet-Puffed marshmallows, a Nalgene bottle of water, a hip flask of whiskey, a
  folded trail map and an empty enamel mug.
requests:
  - text: "It's getting dark and I can't see a thing."
    kind: need
    targets: [lantern-1, headlamp-1]
  - text: "Pass the Swiss Army knife."
    kind: brand
    targets: [knife-1]
  - text: "Something to get the campfire going."
    kind: use
    targets: [box-1]
  - text: "That pot on the stove, I want to give it a stir."
    kind: reference
    targets: [pot-1]
  - text: "A drink that's not the whiskey."
    kind: negation
    targets: [bottle-1]
  - text: "Any candy or sweets around?"
    kind: category
    targets: [bag-1]
  - text: "The map or the compass, whichever."
    kind: alternative
    targets: [map-1]
    why: "There is no compass, so only the map fits."
  - text: "Something empty I can drink out of."
    kind: combined
    targets: [mug-1]
objects:
  - id: stove-1
    category: camp stove
    position: [-0.35, 0.40, 0.05]
  - id: pot-1
    category: pot
    contents: chili
    rests_on: stove-1
    position: [-0.35, 0.40, 0.16]
  - id: lantern-1
    category: lantern
    position: [0.00, 0.55, 0.12]
  - id: headlamp-1
    category: headlamp
    position: [0.15, 0.20, 0.02]
  - id: knife-1
    category: pocketknife
    brand: victorinox
    product: swiss army knife
    position: [0.25, 0.15, 0.01]
  - id: box-1
    category: box
    contents: matches
    position: [-0.10, 0.20, 0.01]
  - id: bag-1
    category: bag
    brand: jet-puffed
    contents: marshmallows
    position: [0.05, 0.35, 0.05]
  - id: bottle-1
    category: bottle
    brand: nalgene
    contents: water
    position: [0.35, 0.40, 0.10]
  - id: flask-1
    category: hip flask
    contents: whiskey
    position: [0.45, 0.30, 0.06]
  - id: map-1
    category: map
    state: folded
    position: [0.40, 0.12, 0.005]
  - id: mug-1
    category: mug
    material: enamel
    state: empty
    position: [-0.20, 0.15, 0.04]
