name: g12a-coffee-table
batch: "grounding-r12a"
description: >
  A living-room coffee table: a black TV remote, a silver Apple TV remote, a
  bowl of popcorn, a can of Pepsi, a can of Dr Pepper, a green bottle of
  Heineken, a National Geographic magazine, a cork coaster, an unlit vanilla
  candle, a Hershey's chocolate bar, a folded wool blanket and a Bic lighter.
requests:
  - text: "chuck me the Bic"
    kind: brand
    targets: [lighter-1]
    why: The only Bic here is the lighter.
  - text: "I fancy something salty"
    kind: property
    targets: [popcorn-1]
  - text: "I'm absolutely freezing"
    kind: need
    targets: [blanket-1]
  - text: "any soda apart from the Pepsi"
    kind: negation
    targets: [can-2]
  - text: "I want to change the channel, pass me that, the black one"
    kind: reference
    targets: [remote-1]
  - text: "chocolate or popcorn, I don't mind which"
    kind: alternative
    targets: [chocolate-1, popcorn-1]
  - text: "anything vanilla-flavoured I could eat?"
    kind: combined
    targets: []
    why: The vanilla thing is a scented candle, not food.
  - text: "a beer"
    kind: category
    targets: [beer-1]
objects:
  - id: remote-1
    category: remote
    kind: tv
    color: black
    position: [-0.40, 0.15, 0.01]
  - id: remote-2
    category: remote
    brand: apple tv
    color: silver
    position: [-0.30, 0.18, 0.01]
  - id: popcorn-1
    category: bowl
    contents: popcorn
    position: [0.00, 0.35, 0.06]
  - id: can-1
    category: can
    brand: pepsi
    contents: cola
    position: [0.20, 0.25, 0.06]
  - id: can-2
    category: can
    brand: dr pepper
    contents: soda
    position: [0.28, 0.25, 0.06]
  - id: beer-1
    category: bottle
    brand: heineken
    contents: beer
    color: green
    position: [0.35, 0.35, 0.12]
  - id: magazine-1
    category: magazine
    brand: national geographic
    position: [-0.20, 0.50, 0.005]
  - id: coaster-1
    category: coaster
    material: cork
    position: [0.20, 0.10, 0.003]
  - id: candle-1
    category: candle
    scent: vanilla
    state: unlit
    position: [0.50, 0.55, 0.05]
  - id: chocolate-1
    category: chocolate bar
    brand: hershey's
    position: [-0.05, 0.15, 0.005]
  - id: blanket-1
    category: blanket
    material: wool
    state: folded
    position: [-0.50, 0.55, 0.08]
  - id: lighter-1
    category: lighter
    brand: bic
    position: [0.45, 0.40, 0.01]
