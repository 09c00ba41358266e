name: g5b-birthday-party
batch: "grounding-r5b"
description: >
  A kid's birthday party table with a chocolate cake with candles on it, a
  cake knife, a lighter, a stack of paper plates, a pile of napkins, a bowl
  of M&M's, a jug of pink lemonade, three party hats (one blue, one green,
  one gold), a wrapped present, a Capri Sun pouch, a roll of tape, and a pair
  of scissors.
requests:
  - text: "Can I have a party hat?"
    kind: category
    targets: [hat-1, hat-2, hat-3]
  - text: "I want a Capri Sun!"
    kind: brand
    targets: [pouch-1]
  - text: "Something chocolatey, please."
    kind: property
    targets: [cake-1, bowl-1]
  - text: "A hat, just not the gold one."
    kind: negation
    targets: [hat-1, hat-2]
  - text: "What are we cutting the cake with?"
    kind: use
    targets: [knife-1]
  - text: "We haven't opened that one yet, hand it here."
    kind: reference
    targets: [present-1]
  - text: "Something sweet to drink that isn't in a pouch."
    kind: combined
    targets: [jug-1]
objects:
  - id: cake-1
    category: cake
    flavor: chocolate
    topping: candles
    position: [0.00, 0.45, 0.06]
  - id: knife-1
    category: cake knife
    position: [0.15, 0.25, 0.005]
  - id: lighter-1
    category: lighter
    position: [-0.15, 0.25, 0.01]
  - id: plates-1
    category: paper plates
    position: [-0.35, 0.30, 0.02]
  - id: napkins-1
    category: napkins
    position: [-0.45, 0.20, 0.02]
  - id: bowl-1
    category: bowl
    contents: "m&m's"
    brand: "m&m's"
    position: [0.30, 0.40, 0.04]
  - id: jug-1
    category: jug
    contents: pink lemonade
    position: [-0.25, 0.60, 0.12]
  - id: hat-1
    category: party hat
    color: blue
    position: [0.40, 0.15, 0.08]
  - id: hat-2
    category: party hat
    color: green
    position: [0.48, 0.20, 0.08]
  - id: hat-3
    category: party hat
    color: gold
    position: [0.55, 0.15, 0.08]
  - id: present-1
    category: present
    state: wrapped
    position: [-0.45, 0.55, 0.08]
  - id: pouch-1
    category: juice pouch
    brand: capri sun
    contents: juice
    position: [0.20, 0.60, 0.06]
  - id: tape-1
    category: tape
    position: [-0.05, 0.15, 0.02]
  - id: scissors-1
    category: scissors
    position: [0.05, 0.12, 0.005]
