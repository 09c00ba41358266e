name: g6b-camping-table
batch: "grounding-r6b"
description: >
  On the picnic table at the campsite: a camp stove with a pot of water sitting
  on it, a green Coleman propane canister, a Bic lighter, a box of matches, a
  can of Bush's baked beans, a bag of Jet-Puffed marshmallows, a Hershey's
  chocolate bar, a box of graham crackers, a headlamp, a water jug, a
  Victorinox pocket knife and a tin mug.
requests:
  - text: "What can I get the stove going with?"
    kind: use
    targets: [lighter-1, box-1]
  - text: "Hand me the Bic."
    kind: brand
    targets: [lighter-1]
  - text: "Anything sweet for after dinner?"
    kind: property
    targets: [bag-1, bar-1, box-2]
  - text: "It's getting way too dark to see what I'm doing."
    kind: need
    targets: [headlamp-1]
  - text: "Something to eat, but not the marshmallows."
    kind: negation
    targets: [can-1, bar-1, box-2]
  - text: "The chocolate or the marshmallows, either."
    kind: alternative
    targets: [bar-1, bag-1]
  - text: "Pass me the thing I just filled the pot from."
    kind: reference
    targets: [jug-1]
  - text: "Is there a knife anywhere?"
    kind: category
    targets: [knife-1]
objects:
  - id: stove-1
    category: camp stove
    position: [-0.30, 0.40, 0.05]
  - id: pot-1
    category: pot
    contents: water
    rests_on: stove-1
    position: [-0.30, 0.40, 0.16]
  - id: canister-1
    category: canister
    brand: coleman
    contents: propane
    color: green
    position: [-0.50, 0.35, 0.10]
  - id: lighter-1
    category: lighter
    brand: bic
    position: [-0.15, 0.15, 0.01]
  - id: box-1
    category: box
    contents: matches
    position: [-0.08, 0.12, 0.01]
  - id: can-1
    category: can
    brand: "bush's"
    contents: baked beans
    position: [0.05, 0.35, 0.06]
  - id: bag-1
    category: bag
    brand: jet-puffed
    contents: marshmallows
    position: [0.15, 0.45, 0.06]
  - id: bar-1
    category: chocolate bar
    brand: "hershey's"
    position: [0.20, 0.20, 0.01]
  - id: box-2
    category: box
    contents: graham crackers
    position: [0.28, 0.38, 0.08]
  - id: headlamp-1
    category: headlamp
    position: [0.35, 0.12, 0.02]
  - id: jug-1
    category: jug
    contents: water
    position: [0.50, 0.50, 0.18]
  - id: knife-1
    category: pocket knife
    brand: victorinox
    position: [0.42, 0.20, 0.01]
  - id: mug-1
    category: mug
    material: tin
    position: [0.10, 0.08, 0.04]
