name: g13b-picnic
batch: "grounding-r13b"
description: >
  A picnic blanket is spread with a wicker basket holding two paper-wrapped
  sandwiches, a thermos of hot tea, a can of Sprite, a bottle of Minute Maid
  lemonade, a bag of Lay's chips, a bunch of grapes, a slice of watermelon, a
  tube of Banana Boat sunscreen, a can of Off! bug spray, and a Frisbee.
requests:
  - text: "The mosquitoes are eating me alive out here."
    kind: need
    targets: [spray-1]
  - text: "Anything with a citrus flavor?"
    kind: property
    targets: [can-1, bottle-1]
    why: "Sprite is lemon-lime and the lemonade is lemon."
  - text: "Toss me the Lay's."
    kind: brand
    targets: [bag-1]
  - text: "Is there any fruit left?"
    kind: category
    targets: [grapes-1, watermelon-1]
  - text: "I'll take a sandwich or some chips, whatever's easiest to reach."
    kind: alternative
    targets: [sandwich-1, sandwich-2, bag-1]
  - text: "Something we can toss back and forth on the grass."
    kind: use
    targets: [frisbee-1]
  - text: "Something sweet to drink that isn't a soda."
    kind: combined
    targets: [bottle-1]
    why: "The tea is not said to be sweetened; the lemonade is sweet and not a soda."
objects:
  - id: basket-1
    category: basket
    material: wicker
    position: [-0.50, 0.60, 0.12]
  - id: sandwich-1
    category: sandwich
    wrapping: paper
    position: [-0.52, 0.60, 0.08]
    in: basket-1
  - id: sandwich-2
    category: sandwich
    wrapping: paper
    position: [-0.48, 0.60, 0.08]
    in: basket-1
  - id: thermos-1
    category: thermos
    contents: tea
    state: hot
    position: [-0.25, 0.40, 0.12]
  - id: can-1
    category: can
    brand: sprite
    contents: lemon-lime soda
    position: [-0.10, 0.30, 0.06]
  - id: bottle-1
    category: bottle
    brand: minute maid
    contents: lemonade
    position: [0.00, 0.35, 0.10]
  - id: bag-1
    category: bag
    brand: "lay's"
    contents: chips
    position: [0.15, 0.50, 0.08]
  - id: grapes-1
    category: grapes
    position: [0.30, 0.30, 0.03]
  - id: watermelon-1
    category: watermelon
    state: sliced
    position: [0.40, 0.20, 0.03]
  - id: sunscreen-1
    category: sunscreen
    brand: banana boat
    position: [0.55, 0.55, 0.02]
  - id: spray-1
    category: bug spray
    brand: "off!"
    position: [0.60, 0.40, 0.08]
  - id: frisbee-1
    category: frisbee
    position: [0.20, 0.80, 0.01]
