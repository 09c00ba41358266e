name: g10b-camp-table
batch: "grounding-r10b"
description: >
  A folding camp table with a switched-off lantern, a camp stove with a pot of
  boiling water sitting on it, a Bic lighter, a matchbox, a bag of Jet-Puffed
  marshmallows, a Hershey's chocolate bar, a box of graham crackers, a Swiss
  Army knife, a can of Bush's baked beans, a trail map and a metal canteen of
  water.
requests:
  - text: "Something to light the stove with."
    kind: use
    targets: [lighter-1, matches-1]
  - text: "Chocolate or marshmallows — I'm making s'mores either way."
    kind: alternative
    targets: [chocolate-1, bag-1]
  - text: "It's getting properly dark out here."
    kind: need
    targets: [lantern-1]
  - text: "That pot's boiling over — grab it for me."
    kind: reference
    targets: [pot-1]
  - text: "Anything I can open this tin of beans with?"
    kind: use
    targets: [knife-1]
    why: a Swiss Army knife has a can opener.
  - text: "Something sweet, not the chocolate."
    kind: combined
    targets: [bag-1, crackers-1]
    why: marshmallows and graham crackers are the other sweet things.
  - text: "A snack, please — anything."
    kind: category
    targets: [bag-1, chocolate-1, crackers-1]
    why: the beans need cooking and are not a snack.
  - text: "My phone's about to die."
    kind: need
    targets: []
    why: there is no charger or power bank on the table.
objects:
  - id: lantern-1
    category: lantern
    state: "off"
    position: [-0.45, 0.45, 0.12]
  - id: stove-1
    category: camp stove
    position: [0.30, 0.45, 0.05]
  - id: pot-1
    category: pot
    contents: water
    state: boiling
    position: [0.30, 0.45, 0.15]
    rests_on: stove-1
  - id: lighter-1
    category: lighter
    brand: bic
    position: [0.10, 0.20, 0.01]
  - id: matches-1
    category: matchbox
    position: [0.15, 0.22, 0.01]
  - id: bag-1
    category: bag
    brand: "jet-puffed"
    contents: marshmallows
    position: [-0.20, 0.20, 0.06]
  - id: chocolate-1
    category: chocolate bar
    brand: "hershey's"
    position: [-0.10, 0.10, 0.005]
  - id: crackers-1
    category: box
    contents: graham crackers
    position: [-0.30, 0.30, 0.08]
  - id: knife-1
    category: pocket knife
    brand: swiss army
    position: [0.00, 0.05, 0.01]
  - id: can-1
    category: can
    brand: "bush's"
    contents: baked beans
    position: [0.45, 0.20, 0.06]
  - id: map-1
    category: map
    kind: trail
    position: [0.00, 0.35, 0.003]
  - id: bottle-1
    category: canteen
    contents: water
    material: metal
    position: [-0.50, 0.10, 0.10]
