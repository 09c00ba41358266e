name: g6b-laundry-counter
batch: "grounding-r6b"
description: >
  On the laundry room counter: a bottle of Tide detergent, a box of Bounce
  dryer sheets, a jug of Clorox bleach, a spray bottle of Shout stain remover,
  a bottle of Downy fabric softener, a hot iron, a lint roller, a basket of
  folded towels, a single blue sock, a sewing kit and a card of safety pins.
requests:
  - text: "I just dribbled ketchup down my white shirt."
    kind: need
    targets: [bottle-2, jug-1]
    why: Stain remover is the obvious fix; bleach also works on a white shirt.
  - text: "Hand me the Downy, please."
    kind: brand
    targets: [bottle-3]
  - text: "Careful, which one of these is hot?"
    kind: property
    targets: [iron-1]
  - text: "Something I can hang this shirt on to drip-dry."
    kind: use
    targets: []
    why: There is no hanger, drying rack or clothesline.
  - text: "A bottle, just not the bleach."
    kind: negation
    targets: [bottle-1, bottle-2, bottle-3]
  - text: "Where's the fabric softener got to?"
    kind: category
    targets: [bottle-3, box-1]
    why: Downy is fabric softener; Bounce dryer sheets soften fabric too.
  - text: "Something to fix a loose button, and not the safety pins."
    kind: combined
    targets: [kit-1]
  - text: "Its partner vanished in the dryer. Give me that lonely one."
    kind: reference
    targets: [sock-1]
objects:
  - id: bottle-1
    category: bottle
    brand: tide
    contents: detergent
    position: [-0.50, 0.40, 0.14]
  - id: box-1
    category: box
    brand: bounce
    contents: dryer sheets
    position: [-0.38, 0.42, 0.08]
  - id: jug-1
    category: jug
    brand: clorox
    contents: bleach
    position: [-0.26, 0.45, 0.15]
  - id: bottle-2
    category: spray bottle
    brand: shout
    contents: stain remover
    position: [-0.15, 0.35, 0.12]
  - id: bottle-3
    category: bottle
    brand: downy
    contents: fabric softener
    position: [-0.05, 0.42, 0.14]
  - id: iron-1
    category: iron
    state: hot
    position: [0.10, 0.20, 0.07]
  - id: roller-1
    category: lint roller
    position: [0.22, 0.12, 0.02]
  - id: basket-1
    category: basket
    contents: folded towels
    position: [0.40, 0.45, 0.15]
  - id: sock-1
    category: sock
    color: blue
    position: [0.30, 0.10, 0.01]
  - id: kit-1
    category: sewing kit
    position: [0.45, 0.15, 0.03]
  - id: card-1
    category: card
    contents: safety pins
    position: [0.55, 0.20, 0.01]
