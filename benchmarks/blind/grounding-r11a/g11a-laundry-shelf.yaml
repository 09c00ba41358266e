name: g11a-laundry-shelf
batch: "grounding-r11a"
description: >
  A laundry-room counter: a bottle of Tide detergent, a box of Downy dryer
  sheets, a Tide to Go stain pen, a lint roller, a basket holding two clean
  folded towels, a single dirty sock, a jug of bleach, a can of Febreze, a
  bag of clothespins, an iron, and a pack of Oreos someone left there.
requests:
  - text: "Hand me the Tide."
    kind: brand
    targets: [bottle-1, pen-1]
    why: Both the detergent and the stain pen are Tide products.
  - text: "The dog's shed all over my black pants."
    kind: need
    targets: [lint-roller-1]
  - text: "Something for this grass stain, but no bleach, these are colors."
    kind: negation
    targets: [pen-1, bottle-1]
    why: The stain pen is made for this; detergent also lifts stains. Bleach is ruled out.
  - text: "Anything that smells nice?"
    kind: property
    targets: [can-1, box-1]
    why: Febreze and dryer sheets are scented; nothing else is described as having a scent.
  - text: "That sock, the dirty one, toss it over."
    kind: reference
    targets: [sock-1]
  - text: "Grab me a towel from the basket."
    kind: category
    targets: [towel-1, towel-2]
  - text: "Something to get the wrinkles out that isn't a spray."
    kind: combined
    targets: [iron-1]
  - text: "Either the dryer sheets or the clothespins, I'm hanging the rest out."
    kind: alternative
    targets: [box-1, bag-1]
objects:
  - id: bottle-1
    category: bottle
    brand: "tide"
    contents: "laundry detergent"
    position: [-0.45, 0.50, 0.15]
  - id: box-1
    category: box
    brand: "downy"
    contents: "dryer sheets"
    position: [-0.30, 0.50, 0.08]
  - id: pen-1
    category: stain pen
    brand: "tide"
    product: "tide to go"
    position: [-0.20, 0.20, 0.01]
  - id: lint-roller-1
    category: lint roller
    position: [-0.10, 0.25, 0.03]
  - id: basket-1
    category: laundry basket
    position: [0.10, 0.50, 0.12]
  - id: towel-1
    category: towel
    state: "clean"
    in: basket-1
    position: [0.08, 0.50, 0.08]
  - id: towel-2
    category: towel
    state: "clean"
    in: basket-1
    position: [0.12, 0.50, 0.12]
  - id: sock-1
    category: sock
    state: "dirty"
    position: [0.00, 0.15, 0.01]
  - id: jug-1
    category: jug
    contents: "bleach"
    position: [0.35, 0.55, 0.15]
  - id: can-1
    category: spray can
    brand: "febreze"
    position: [0.30, 0.30, 0.10]
  - id: bag-1
    category: bag
    contents: "clothespins"
    position: [0.45, 0.25, 0.04]
  - id: iron-1
    category: iron
    position: [0.50, 0.45, 0.07]
  - id: pack-1
    category: cookie pack
    brand: "oreo"
    position: [0.20, 0.18, 0.03]
