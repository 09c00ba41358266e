name: g11b-laundry-shelf
batch: "grounding-r11b"
description: >
  A shelf in the laundry room with a jug of Tide detergent, a box of Bounce
  dryer sheets, a bottle of Clorox bleach, a Tide to Go stain pen, a spray
  bottle of Shout stain remover, a lint roller, a bag of clothespins, an iron
  that is still warm, a lone black sock and a lone white sock, a wooden hanger,
  and a small sewing kit.
requests:
  - text: "I just dripped ketchup on my shirt."
    kind: need
    targets: [pen-1, bottle-2]
    why: "Both stain removers fit; bleach would ruin a coloured shirt."
  - text: "Hand me the Clorox, carefully."
    kind: brand
    targets: [bottle-1]
  - text: "Something to get the dog hair off my coat?"
    kind: use
    targets: [roller-1]
  - text: "A sock, not the black one."
    kind: negation
    targets: [sock-2]
  - text: "Is anything here still warm?"
    kind: property
    targets: [iron-1]
  - text: "This button is hanging by a thread, bring me that kit."
    kind: reference
    targets: [kit-1]
  - text: "A stain remover that isn't made by Tide."
    kind: combined
    targets: [bottle-2]
  - text: "The bleach or the detergent, I'm washing whites."
    kind: alternative
    targets: [bottle-1, jug-1]
objects:
  - id: jug-1
    category: jug
    brand: "tide"
    contents: detergent
    position: [-0.45, 0.20, 0.14]
  - id: box-1
    category: box
    brand: "bounce"
    contents: dryer sheets
    position: [-0.30, 0.20, 0.07]
  - id: bottle-1
    category: bottle
    brand: "clorox"
    contents: bleach
    position: [-0.18, 0.22, 0.14]
  - id: pen-1
    category: stain pen
    brand: "tide to go"
    position: [-0.08, 0.10, 0.01]
  - id: bottle-2
    category: spray bottle
    brand: "shout"
    contents: stain remover
    position: [0.00, 0.22, 0.12]
  - id: roller-1
    category: lint roller
    position: [0.10, 0.12, 0.03]
  - id: bag-1
    category: bag
    contents: clothespins
    position: [0.18, 0.25, 0.04]
  - id: iron-1
    category: iron
    state: warm
    position: [0.30, 0.25, 0.07]
  - id: sock-1
    category: sock
    color: black
    position: [0.35, 0.10, 0.01]
  - id: sock-2
    category: sock
    color: white
    position: [0.42, 0.10, 0.01]
  - id: hanger-1
    category: hanger
    material: wood
    position: [0.00, 0.45, 0.01]
  - id: kit-1
    category: sewing kit
    position: [0.45, 0.35, 0.03]
