name: g4b-camping-table
batch: "grounding-r4b"
description: >
  A folding camping table. A camping stove stands on it with a small pot of
  water on the burner, and the pot's lid sits on top of the pot. There is also a
  lantern, a Maglite flashlight, a Victorinox pocket knife, a can of OFF! bug
  spray, a bag of marshmallows, an oat Clif bar, a Hershey's chocolate bar, a
  Nalgene bottle of water, a can of baked beans, a lighter, and a bottle of
  Banana Boat sunscreen.
requests:
  - text: "The mosquitoes are eating me alive out here."
    kind: need
    targets: [spray-1]
  - text: "Got a banana?"
    kind: category
    targets: []
    why: "Banana Boat is a sunscreen brand; there is no fruit on the table."
  - text: "What can I get the stove going with?"
    kind: use
    targets: [lighter-1]
  - text: "Anything with a blade?"
    kind: property
    targets: [knife-1]
  - text: "Marshmallows or the chocolate, I'm doing s'mores."
    kind: alternative
    targets: [bag-1, bar-2]
  - text: "I need a light, but not the flashlight, its batteries are almost gone."
    kind: negation
    targets: [lantern-1]
  - text: "Something sweet to nibble on, and leave the marshmallows alone, they're for the fire."
    kind: combined
    targets: [bar-1, bar-2]
    why: "The Clif bar and the chocolate bar are the sweet snacks besides the marshmallows."
  - text: "That thing sitting on top of the pot, pass it to me."
    kind: reference
    targets: [lid-1]
objects:
  - id: stove-1
    category: camping stove
    position: [-0.25, 0.40, 0.06]
  - id: pot-1
    category: pot
    contents: water
    size: small
    position: [-0.25, 0.40, 0.17]
    rests_on: stove-1
  - id: lid-1
    category: lid
    position: [-0.25, 0.40, 0.23]
    rests_on: pot-1
  - id: lantern-1
    category: lantern
    position: [0.40, 0.50, 0.12]
  - id: flashlight-1
    category: flashlight
    brand: maglite
    position: [0.30, 0.15, 0.02]
  - id: knife-1
    category: pocket knife
    brand: victorinox
    position: [0.10, 0.10, 0.01]
  - id: spray-1
    category: can
    contents: bug spray
    brand: "off"
    position: [0.50, 0.30, 0.08]
  - id: bag-1
    category: bag
    contents: marshmallows
    position: [0.00, 0.30, 0.04]
  - id: bar-1
    category: granola bar
    brand: clif
    flavor: oat
    position: [0.15, 0.25, 0.01]
  - id: bar-2
    category: chocolate bar
    brand: "hershey's"
    position: [0.20, 0.30, 0.01]
  - id: bottle-1
    category: water bottle
    contents: water
    brand: nalgene
    position: [-0.50, 0.20, 0.10]
  - id: can-1
    category: can
    contents: baked beans
    position: [-0.05, 0.55, 0.06]
  - id: lighter-1
    category: lighter
    position: [-0.10, 0.15, 0.01]
  - id: bottle-2
    category: bottle
    contents: sunscreen
    brand: banana boat
    position: [0.55, 0.10, 0.08]
