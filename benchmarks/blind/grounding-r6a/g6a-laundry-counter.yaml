name: g6a-laundry-counter
batch: "grounding-r6a"
description: >
  A laundry-room counter with a jug of Tide detergent, a bottle of Clorox
  bleach, a box of Bounce dryer sheets, a Tide to Go stain pen, a laundry
  basket holding a black sock, a white sock and a white T-shirt with a coffee
  stain on it, a hot iron, a lint roller, a wire hanger and a bag of
  clothespins.
requests:
  - text: Pass me the Tide.
    kind: brand
    targets: [jug-1, pen-1]
    why: Both the detergent and the Tide to Go pen are Tide products.
  - text: I just dribbled ketchup down my shirt and I'm leaving in two minutes.
    kind: need
    targets: [pen-1]
    why: The stain pen is the quick fix; there's no time to run a wash.
  - text: That shirt with the stain, fish it out of the basket for me.
    kind: reference
    targets: [shirt-1]
  - text: Fish me out a sock. Not the black one, though.
    kind: negation
    targets: [sock-2]
  - text: My coat's covered in cat hair. What'll get it off?
    kind: use
    targets: [roller-1]
  - text: Hand me something white.
    kind: property
    targets: [sock-2, shirt-1]
    why: Only the sock and the T-shirt are described as white.
  - text: A cleaner that won't bleach my colours.
    kind: combined
    targets: [jug-1, pen-1]
    why: The detergent and the stain pen clean without bleach; Clorox is bleach.
  - text: A hanger or some clothespins, I need to hang this up.
    kind: alternative
    targets: [hanger-1, bag-1]
objects:
  - id: jug-1
    category: jug
    brand: tide
    contents: laundry detergent
    position: [-0.5, 0.5, 0.15]
  - id: bottle-1
    category: bottle
    brand: clorox
    contents: bleach
    position: [-0.38, 0.5, 0.14]
  - id: box-1
    category: box
    brand: bounce
    contents: dryer sheets
    position: [-0.25, 0.45, 0.07]
  - id: pen-1
    category: stain pen
    brand: tide to go
    position: [-0.15, 0.2, 0.01]
  - id: basket-1
    category: laundry basket
    position: [0.3, 0.45, 0.15]
  - id: sock-1
    category: sock
    color: black
    position: [0.25, 0.42, 0.05]
    in: basket-1
  - id: sock-2
    category: sock
    color: white
    position: [0.3, 0.48, 0.05]
    in: basket-1
  - id: shirt-1
    category: t-shirt
    color: white
    state: stained
    position: [0.35, 0.45, 0.07]
    in: basket-1
  - id: iron-1
    category: iron
    state: hot
    position: [0.0, 0.35, 0.07]
  - id: roller-1
    category: lint roller
    position: [0.1, 0.15, 0.02]
  - id: hanger-1
    category: hanger
    material: wire
    position: [-0.3, 0.15, 0.005]
  - id: bag-1
    category: bag
    contents: clothespins
    position: [0.5, 0.15, 0.04]
