name: g11a-living-room-coffee-table
batch: "grounding-r11a"
description: >
  A living-room coffee table on movie night: a TV remote, a PlayStation
  controller, a bowl of popcorn, a can of Diet Pepsi, a bottle of Mountain
  Dew, a coaster, a lit scented candle, a stack of magazines, a bag of
  M&M's, a pair of AirPods in their charging case, and a small potted plant.
requests:
  - text: "This show is awful, I want to flip the channel."
    kind: need
    targets: [remote-1]
  - text: "Give me the Dew."
    kind: brand
    targets: [bottle-1]
  - text: "Something on there is burning. Blow it out, would you?"
    kind: property
    targets: [candle-1]
  - text: "Is there any soda without caffeine?"
    kind: combined
    targets: []
    why: Diet Pepsi and Mountain Dew both contain caffeine.
  - text: "I could really go for some chocolate."
    kind: category
    targets: [bag-1]
  - text: "Popcorn or M&M's, I don't mind which."
    kind: alternative
    targets: [bowl-1, bag-1]
  - text: "The thing my earbuds are charging in, toss it here."
    kind: reference
    targets: [case-1]
  - text: "Is there something I can flip through during the ads?"
    kind: use
    targets: [magazines-1]
objects:
  - id: remote-1
    category: remote
    position: [-0.40, 0.20, 0.01]
  - id: controller-1
    category: game controller
    brand: "playstation"
    position: [-0.25, 0.25, 0.03]
  - id: bowl-1
    category: bowl
    contents: "popcorn"
    position: [0.00, 0.40, 0.06]
  - id: can-1
    category: can
    brand: "pepsi"
    product: "diet pepsi"
    contents: "cola"
    position: [0.18, 0.30, 0.06]
  - id: bottle-1
    category: bottle
    brand: "mountain dew"
    contents: "soda"
    position: [0.28, 0.35, 0.12]
  - id: coaster-1
    category: coaster
    position: [0.35, 0.20, 0.00]
  - id: candle-1
    category: candle
    state: "lit"
    kind: "scented"
    position: [-0.10, 0.60, 0.05]
  - id: magazines-1
    category: magazine stack
    position: [0.45, 0.55, 0.04]
  - id: bag-1
    category: bag
    brand: "m&m's"
    contents: "chocolate candies"
    position: [0.10, 0.20, 0.02]
  - id: case-1
    category: earbud case
    brand: "airpods"
    position: [-0.40, 0.45, 0.02]
  - id: earbuds-1
    category: earbuds
    brand: "airpods"
    in: case-1
    position: [-0.40, 0.45, 0.02]
  - id: plant-1
    category: potted plant
    size: 1
    position: [0.50, 0.65, 0.10]
