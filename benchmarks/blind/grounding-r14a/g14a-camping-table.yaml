name: g14a-camping-table
batch: "grounding-r14a"
description: >
  A folding table at the campsite. A Coleman camp stove has a pot of boiling
  water on it. Around it are a box of matches, a Bic lighter, a bag of
  marshmallows, a Hershey's bar, a box of graham crackers, a headlamp, a
  Victorinox Swiss Army knife, a can of Bush's baked beans, a can opener, a
  jug of water and a can of bear spray.
requests:
  - text: "Matches or a lighter, I've got to get the stove lit."
    kind: alternative
    targets: [box-1, lighter-1]
  - text: "Where's the Bic?"
    kind: brand
    targets: [lighter-1]
  - text: "Something for the s'mores that isn't the chocolate"
    kind: combined
    targets: [bag-1, box-2]
  - text: "I can't see a thing out here."
    kind: need
    targets: [headlamp-1]
  - text: "I'm craving something sweet."
    kind: property
    targets: [bag-1, bar-1, box-2]
  - text: "Something to open the beans"
    kind: use
    targets: [opener-1, knife-1]
    why: Swiss Army knives usually have a can opener
  - text: "Water, but not the boiling stuff"
    kind: negation
    targets: [jug-1]
  - text: "Grab the thing the water's boiling on."
    kind: reference
    targets: [stove-1]
objects:
  - id: stove-1
    category: camp stove
    brand: coleman
    position: [-0.30, 0.40, 0.06]
  - id: pot-1
    category: pot
    contents: water
    state: boiling
    position: [-0.30, 0.40, 0.18]
    rests_on: stove-1
  - id: box-1
    category: box
    contents: matches
    position: [-0.10, 0.15, 0.01]
  - id: lighter-1
    category: lighter
    brand: bic
    position: [-0.05, 0.12, 0.01]
  - id: bag-1
    category: bag
    contents: marshmallows
    position: [0.05, 0.40, 0.05]
  - id: bar-1
    category: chocolate bar
    brand: hershey's
    position: [0.12, 0.30, 0.01]
  - id: box-2
    category: box
    contents: graham crackers
    position: [0.20, 0.40, 0.05]
  - id: headlamp-1
    category: headlamp
    position: [0.30, 0.15, 0.02]
  - id: knife-1
    category: pocket knife
    brand: victorinox
    kind: swiss army
    position: [0.38, 0.12, 0.01]
  - id: can-1
    category: can
    brand: bush's
    contents: baked beans
    position: [0.40, 0.35, 0.06]
  - id: opener-1
    category: can opener
    position: [0.45, 0.22, 0.01]
  - id: jug-1
    category: jug
    contents: water
    position: [-0.45, 0.15, 0.15]
  - id: spray-1
    category: bear spray
    position: [0.00, 0.55, 0.10]
