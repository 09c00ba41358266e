name: g8b-laundry-counter
batch: "grounding-r8b"
description: >
  A laundry-room counter with a bottle of Tide detergent, a box of Bounce
  dryer sheets, a bottle of Clorox bleach, a Tide stain remover pen, a laundry
  basket holding a clean white shirt and one black sock, a lint roller, a jar
  of quarters, a wire hanger and a can of spray starch.
requests:
  - text: "Pass me a cleaning product, any of them."
    kind: category
    targets: [bottle-1, bottle-2, pen-1]
    why: Detergent, bleach and the stain pen clean; dryer sheets and starch do not really.
  - text: "Something to wear, I'm freezing."
    kind: category
    targets: [shirt-1, sock-1]
  - text: "I just spilled coffee down my front."
    kind: need
    targets: [pen-1, bottle-1]
    why: The stain pen is the obvious fix; the detergent would also do.
  - text: "The Tide, but not the detergent."
    kind: combined
    targets: [pen-1]
  - text: "Which of these would be poisonous if a kid drank it? Put it up high."
    kind: property
    targets: [bottle-1, bottle-2]
  - text: "The dryer takes coins, what've we got?"
    kind: use
    targets: [jar-1]
  - text: "That sock's lost its partner again, just give it to me."
    kind: reference
    targets: [sock-1]
  - text: "Clothes that aren't white or black."
    kind: negation
    targets: []
    why: The only clothes are a white shirt and a black sock.
objects:
  - id: bottle-1
    category: bottle
    brand: tide
    contents: laundry detergent
    position: [-0.45, 0.40, 0.14]
  - id: box-1
    category: box
    brand: bounce
    contents: dryer sheets
    position: [-0.30, 0.40, 0.08]
  - id: bottle-2
    category: bottle
    brand: clorox
    contents: bleach
    position: [-0.15, 0.45, 0.14]
  - id: pen-1
    category: stain remover pen
    brand: tide
    position: [0.00, 0.10, 0.01]
  - id: basket-1
    category: laundry basket
    position: [0.30, 0.30, 0.15]
  - id: shirt-1
    category: shirt
    color: white
    state: clean
    position: [0.28, 0.30, 0.08]
    in: basket-1
  - id: sock-1
    category: sock
    color: black
    position: [0.33, 0.28, 0.06]
    in: basket-1
  - id: roller-1
    category: lint roller
    position: [-0.10, 0.15, 0.02]
  - id: jar-1
    category: jar
    contents: quarters
    position: [0.10, 0.40, 0.06]
  - id: hanger-1
    category: hanger
    material: wire
    position: [0.10, 0.10, 0.005]
  - id: can-1
    category: can
    contents: spray starch
    position: [0.55, 0.40, 0.12]
