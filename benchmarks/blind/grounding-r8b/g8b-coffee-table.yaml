name: g8b-coffee-table
batch: "grounding-r8b"
description: >
  A living-room coffee table with a Samsung TV remote and a Roku remote, a
  bowl of popcorn, a can of Pepsi, a can of Dr Pepper, a bottle of Heineken, a
  magazine, a coaster, a vanilla Yankee Candle, a Bic lighter, a dish of M&M's
  and an Xbox controller.
requests:
  - text: "Where's the Bic got to?"
    kind: brand
    targets: [lighter-1]
  - text: "A soda, anything but the Pepsi."
    kind: negation
    targets: [can-2]
  - text: "I'm craving something salty."
    kind: property
    targets: [bowl-1]
  - text: "Hand me the clicker."
    kind: category
    targets: [remote-1, remote-2]
    why: Either remote could be the clicker.
  - text: "That beer's going to leave a ring, pass it and I'll put it on the coaster."
    kind: reference
    targets: [bottle-1]
  - text: "Something fizzy without any alcohol."
    kind: combined
    targets: [can-1, can-2]
  - text: "What can I light the candle with?"
    kind: use
    targets: [lighter-1]
  - text: "Popcorn or M&M's, surprise me."
    kind: alternative
    targets: [bowl-1, dish-1]
objects:
  - id: remote-1
    category: remote
    brand: samsung
    position: [-0.40, 0.15, 0.01]
  - id: remote-2
    category: remote
    brand: roku
    position: [-0.32, 0.18, 0.01]
  - id: bowl-1
    category: bowl
    contents: popcorn
    position: [0.00, 0.35, 0.06]
  - id: can-1
    category: can
    brand: pepsi
    contents: cola
    position: [0.20, 0.20, 0.06]
  - id: can-2
    category: can
    brand: dr pepper
    position: [0.27, 0.22, 0.06]
  - id: bottle-1
    category: bottle
    brand: heineken
    contents: beer
    position: [0.35, 0.25, 0.12]
  - id: magazine-1
    category: magazine
    position: [-0.15, 0.45, 0.005]
  - id: coaster-1
    category: coaster
    position: [0.45, 0.10, 0.005]
  - id: candle-1
    category: candle
    brand: yankee candle
    scent: vanilla
    position: [-0.45, 0.50, 0.06]
  - id: lighter-1
    category: lighter
    brand: bic
    position: [-0.35, 0.45, 0.01]
  - id: dish-1
    category: dish
    brand: m&m's
    contents: candy
    position: [0.10, 0.50, 0.03]
  - id: controller-1
    category: game controller
    brand: xbox
    position: [0.50, 0.45, 0.03]
