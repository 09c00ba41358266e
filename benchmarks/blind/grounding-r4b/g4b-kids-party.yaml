name: g4b-kids-party
batch: "grounding-r4b"
description: >
  A kids' birthday party table. There is a chocolate cake, a cake knife, a red
  balloon and a blue balloon tied to the table, a bag of Haribo gummy bears, a
  paper cup of apple juice, a paper cup of fruit punch, a bottle of water, a
  party hat, an empty paper plate, a pack of wet wipes, a Crayola marker, and a
  wrapped present.
requests:
  - text: "Oh no, he's got frosting all over his face."
    kind: need
    targets: [wipes-1]
  - text: "Something to slice the cake, please."
    kind: use
    targets: [knife-1]
  - text: "Grab me the Crayola, she wants to sign the card."
    kind: brand
    targets: [marker-1]
  - text: "A balloon, any but the red one."
    kind: negation
    targets: [balloon-2]
  - text: "That cup of punch I poured, hand it back."
    kind: reference
    targets: [cup-2]
  - text: "Is there a fork or a spoon for the cake?"
    kind: alternative
    targets: []
    why: "The cake knife is the only cutlery."
  - text: "A sweet treat that isn't cake."
    kind: combined
    targets: [bag-1]
    why: "The gummy bears are the only other sweet to eat."
  - text: "Something to drink for the little ones."
    kind: category
    targets: [cup-1, cup-2, bottle-1]
objects:
  - id: cake-1
    category: cake
    flavor: chocolate
    position: [0.00, 0.45, 0.06]
  - id: knife-1
    category: cake knife
    position: [0.15, 0.30, 0.01]
  - id: balloon-1
    category: balloon
    color: red
    position: [-0.50, 0.60, 0.40]
  - id: balloon-2
    category: balloon
    color: blue
    position: [0.50, 0.60, 0.40]
  - id: bag-1
    category: bag
    contents: gummy bears
    brand: haribo
    position: [-0.30, 0.30, 0.03]
  - id: cup-1
    category: paper cup
    contents: apple juice
    position: [-0.15, 0.15, 0.05]
  - id: cup-2
    category: paper cup
    contents: fruit punch
    position: [0.25, 0.15, 0.05]
  - id: bottle-1
    category: bottle
    contents: water
    position: [0.40, 0.35, 0.10]
  - id: hat-1
    category: party hat
    position: [-0.40, 0.10, 0.08]
  - id: plate-1
    category: paper plate
    state: empty
    position: [0.05, 0.15, 0.01]
  - id: wipes-1
    category: wet wipes
    position: [0.45, 0.10, 0.02]
  - id: marker-1
    category: marker
    brand: crayola
    position: [-0.05, 0.05, 0.01]
  - id: present-1
    category: present
    state: wrapped
    position: [-0.35, 0.55, 0.08]
