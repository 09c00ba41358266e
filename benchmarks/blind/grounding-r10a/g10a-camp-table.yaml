name: g10a-camp-table
batch: "grounding-r10a"
description: >
  A folding camp table holds a Coleman lantern, a box of matches, a can of
  Off! bug spray, a pocket knife, a bag of marshmallows, two roasting sticks,
  a can of baked beans, a can opener, a full water bottle, an empty water
  bottle, and a roll of toilet paper.
requests:
  - text: The mosquitoes are eating me alive out here.
    kind: need
    targets: [can-1]
  - text: How do I get these beans open?
    kind: use
    targets: [opener-1]
    why: the can opener; nothing says the pocket knife has an opener
  - text: Anything that gives off light?
    kind: property
    targets: [lantern-1, matches-1]
    why: the lantern, and a struck match gives a little light too
  - text: Not the empty bottle, the other one.
    kind: negation
    targets: [bottle-1]
  - text: Nature calls. Hand me that roll.
    kind: reference
    targets: [tp-1]
  - text: A marshmallow or the beans, I'm starving.
    kind: alternative
    targets: [bag-1, can-2]
  - text: Something sharp that folds up.
    kind: combined
    targets: [knife-1]
  - text: My phone's nearly dead and I need to charge it.
    kind: need
    targets: []
    why: there is no charger or power bank on the table
objects:
  - id: lantern-1
    category: lantern
    brand: coleman
    position: [-0.45, 0.50, 0.15]
  - id: matches-1
    category: matches
    position: [-0.35, 0.25, 0.01]
  - id: can-1
    category: spray can
    brand: "off!"
    contents: bug spray
    position: [-0.25, 0.45, 0.09]
  - id: knife-1
    category: pocket knife
    position: [-0.15, 0.15, 0.01]
  - id: bag-1
    category: bag
    contents: marshmallows
    position: [0.00, 0.40, 0.05]
  - id: stick-1
    category: roasting stick
    position: [0.05, 0.20, 0.01]
  - id: stick-2
    category: roasting stick
    position: [0.08, 0.22, 0.01]
  - id: can-2
    category: can
    contents: baked beans
    position: [0.20, 0.35, 0.06]
  - id: opener-1
    category: can opener
    position: [0.25, 0.18, 0.01]
  - id: bottle-1
    category: water bottle
    contents: water
    state: full
    position: [0.35, 0.45, 0.11]
  - id: bottle-2
    category: water bottle
    state: empty
    position: [0.42, 0.45, 0.11]
  - id: tp-1
    category: toilet paper
    shape: roll
    position: [0.52, 0.30, 0.05]
