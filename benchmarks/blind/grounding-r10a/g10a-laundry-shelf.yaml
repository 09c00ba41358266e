name: g10a-laundry-shelf
batch: "grounding-r10a"
description: >
  On the laundry room shelf: a jug of Tide detergent, a box of Bounce dryer
  sheets, a bottle of Clorox bleach, a stain remover pen, a lint roller, a
  basket of clean folded towels, a single dirty sock, a sewing kit, a spray
  bottle of Febreze, and a jar of loose coins.
requests:
  - text: I just dribbled coffee down my shirt and the meeting starts in five minutes.
    kind: need
    targets: [pen-1]
    why: the stain pen is the quick fix; bleach and detergent need a wash
  - text: I need to get the cat hair off my jacket.
    kind: use
    targets: [roller-1]
  - text: Where's the Febreze?
    kind: brand
    targets: [bottle-2]
  - text: Something to put in with the wash that isn't bleach.
    kind: negation
    targets: [jug-1]
    why: the detergent goes in the wash; dryer sheets go in the dryer
  - text: Hand me a towel.
    kind: category
    targets: [basket-1]
    why: the towels are in the basket
  - text: Pass me that lonely one, I'll go find its pair.
    kind: reference
    targets: [sock-1]
  - text: Something in a spray bottle that isn't for laundry.
    kind: combined
    targets: [bottle-2]
  - text: Anything that smells nice?
    kind: property
    targets: [box-1, bottle-2, jug-1]
    why: dryer sheets, Febreze and detergent are all scented
objects:
  - id: jug-1
    category: jug
    brand: tide
    contents: laundry detergent
    position: [-0.45, 0.40, 0.14]
  - id: box-1
    category: box
    brand: bounce
    contents: dryer sheets
    position: [-0.30, 0.40, 0.07]
  - id: bottle-1
    category: bottle
    brand: clorox
    contents: bleach
    position: [-0.18, 0.42, 0.13]
  - id: pen-1
    category: stain remover pen
    position: [-0.08, 0.15, 0.01]
  - id: roller-1
    category: lint roller
    position: [0.02, 0.18, 0.02]
  - id: basket-1
    category: basket
    contents: clean towels
    position: [0.20, 0.40, 0.12]
  - id: sock-1
    category: sock
    state: dirty
    position: [0.12, 0.15, 0.01]
  - id: kit-1
    category: sewing kit
    position: [0.35, 0.20, 0.03]
  - id: bottle-2
    category: spray bottle
    brand: febreze
    contents: air freshener
    position: [0.45, 0.40, 0.12]
  - id: jar-1
    category: jar
    contents: coins
    position: [0.52, 0.20, 0.05]
