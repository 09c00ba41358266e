name: g10b-coffee-table
batch: "grounding-r10b"
description: >
  A living-room coffee table with a black TV remote and a white
  air-conditioner remote, a bowl of popcorn, a can of Pepsi on a coaster, a
  green bottle of Heineken, a glass of iced tea on another coaster, a
  magazine, an unlit vanilla candle, a PlayStation controller and a jar of
  Planters mixed nuts.
requests:
  - text: "It's freezing in here."
    kind: need
    targets: [remote-2]
    why: the air-conditioner remote lets them turn the cooling down.
  - text: "A drink, anything but the Pepsi."
    kind: negation
    targets: [bottle-1, glass-1]
  - text: "Popcorn or nuts — I just want something to munch."
    kind: alternative
    targets: [bowl-1, jar-1]
  - text: "Is that Planters? Pass it over."
    kind: brand
    targets: [jar-1]
  - text: "Lift the Pepsi and give me what it's sitting on."
    kind: reference
    targets: [coaster-1]
  - text: "I want something cold."
    kind: property
    targets: [glass-1]
    why: only the iced tea is said to be cold.
  - text: "Something with caffeine that isn't in a can."
    kind: combined
    targets: [glass-1]
    why: the iced tea; the Pepsi is in a can and beer has no caffeine.
  - text: "Hand me a remote."
    kind: category
    targets: [remote-1, remote-2]
objects:
  - id: remote-1
    category: remote
    kind: tv
    color: black
    position: [-0.40, 0.15, 0.01]
  - id: remote-2
    category: remote
    kind: air conditioner
    color: white
    position: [-0.30, 0.18, 0.01]
  - id: bowl-1
    category: bowl
    contents: popcorn
    position: [0.00, 0.35, 0.05]
  - id: coaster-1
    category: coaster
    position: [0.20, 0.20, 0.003]
  - id: can-1
    category: can
    brand: pepsi
    contents: cola
    position: [0.20, 0.20, 0.066]
    rests_on: coaster-1
  - id: bottle-1
    category: bottle
    brand: heineken
    contents: beer
    color: green
    position: [0.35, 0.30, 0.12]
  - id: coaster-2
    category: coaster
    position: [0.45, 0.15, 0.003]
  - id: glass-1
    category: glass
    contents: iced tea
    state: cold
    position: [0.45, 0.15, 0.066]
    rests_on: coaster-2
  - id: magazine-1
    category: magazine
    position: [-0.15, 0.45, 0.005]
  - id: candle-1
    category: candle
    scent: vanilla
    state: unlit
    position: [-0.45, 0.50, 0.05]
  - id: controller-1
    category: game controller
    brand: playstation
    position: [0.10, 0.08, 0.03]
  - id: jar-1
    category: jar
    brand: planters
    contents: mixed nuts
    position: [0.30, 0.50, 0.07]
