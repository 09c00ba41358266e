name: g14a-coffee-table
batch: "grounding-r14a"
description: >
  On the living-room coffee table there is a Samsung TV remote, an Xbox
  controller, a bowl of popcorn, a can of Pepsi and a bottle of Dr Pepper. There
  is a coaster, a magazine, a lit vanilla candle, a bag of M&M's, a glass of
  iced tea, an AirPods case and a bottle of Purell.
requests:
  - text: "My fingers are all greasy from the popcorn."
    kind: need
    targets: [bottle-2]
  - text: "The soda in the bottle, not the can one"
    kind: combined
    targets: [bottle-1]
  - text: "Something to change the channel"
    kind: use
    targets: [remote-1]
  - text: "Anything to drink but the Pepsi"
    kind: negation
    targets: [bottle-1, glass-1]
  - text: "Which of these has caffeine?"
    kind: property
    targets: [can-1, bottle-1, glass-1]
    why: Pepsi, Dr Pepper and iced tea all contain caffeine
  - text: "A cold drink that doesn't come in a can"
    kind: combined
    targets: [glass-1]
    why: only the iced tea is said to be cold
  - text: "Is there a beer around?"
    kind: category
    targets: []
    why: there are only soft drinks and tea
  - text: "That's still burning — blow it out and bring it over."
    kind: reference
    targets: [candle-1]
objects:
  - id: remote-1
    category: remote
    brand: samsung
    position: [-0.40, 0.15, 0.01]
  - id: controller-1
    category: game controller
    brand: xbox
    position: [-0.30, 0.25, 0.03]
  - id: bowl-1
    category: bowl
    contents: popcorn
    position: [0.00, 0.35, 0.06]
  - id: can-1
    category: can
    brand: pepsi
    contents: cola
    position: [0.15, 0.20, 0.06]
  - id: bottle-1
    category: bottle
    brand: dr pepper
    contents: soda
    position: [0.22, 0.25, 0.11]
  - id: coaster-1
    category: coaster
    position: [0.30, 0.12, 0.00]
  - id: magazine-1
    category: magazine
    position: [-0.15, 0.50, 0.01]
  - id: candle-1
    category: candle
    state: lit
    scent: vanilla
    position: [0.40, 0.50, 0.05]
  - id: bag-1
    category: bag
    brand: m&m's
    contents: chocolate candy
    position: [-0.10, 0.20, 0.02]
  - id: glass-1
    category: glass
    contents: iced tea
    position: [0.30, 0.12, 0.07]
    rests_on: coaster-1
  - id: case-1
    category: earbuds case
    brand: apple
    model: airpods
    position: [-0.25, 0.40, 0.02]
  - id: bottle-2
    category: bottle
    brand: purell
    contents: hand sanitizer
    position: [0.45, 0.25, 0.08]
