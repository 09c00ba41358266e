name: g6b-movie-night
batch: "grounding-r6b"
description: >
  The coffee table is set up for movie night: a big bowl of buttered popcorn,
  a bowl of pretzels, a bag of M&M's, a bag of Skittles, a can of Dr Pepper, a
  can of lime LaCroix, a glass of sweet iced tea, the TV remote, a folded red
  blanket, a lit vanilla candle, a stack of coasters and a Samsung phone.
requests:
  - text: "Got any candy?"
    kind: category
    targets: [bag-1, bag-2]
  - text: "Pass me the Dr Pepper."
    kind: brand
    targets: [can-1]
  - text: "Anything fizzy?"
    kind: property
    targets: [can-1, can-2]
  - text: "I'm freezing, it's like an icebox in here."
    kind: need
    targets: [blanket-1]
  - text: "Hand me the thing I just lit, I want it further from the curtains."
    kind: reference
    targets: [candle-1]
  - text: "Popcorn or pretzels, either one."
    kind: alternative
    targets: [bowl-1, bowl-2]
  - text: "A sweet drink that isn't fizzy."
    kind: combined
    targets: [glass-1]
    why: The iced tea is sweet and still; Dr Pepper and LaCroix are carbonated.
objects:
  - id: bowl-1
    category: bowl
    contents: popcorn
    flavor: buttered
    size: big
    position: [-0.35, 0.35, 0.07]
  - id: bowl-2
    category: bowl
    contents: pretzels
    position: [-0.15, 0.38, 0.05]
  - id: bag-1
    category: bag
    brand: "m&m's"
    contents: candy
    position: [0.00, 0.25, 0.03]
  - id: bag-2
    category: bag
    brand: skittles
    contents: candy
    position: [0.08, 0.28, 0.03]
  - id: can-1
    category: can
    brand: dr pepper
    contents: soda
    position: [0.18, 0.15, 0.06]
  - id: can-2
    category: can
    brand: lacroix
    contents: sparkling water
    flavor: lime
    position: [0.25, 0.16, 0.06]
  - id: glass-1
    category: glass
    contents: sweet iced tea
    state: cold
    position: [0.32, 0.20, 0.07]
  - id: remote-1
    category: remote
    position: [-0.05, 0.08, 0.01]
  - id: blanket-1
    category: blanket
    color: red
    state: folded
    position: [0.50, 0.45, 0.06]
  - id: candle-1
    category: candle
    state: lit
    scent: vanilla
    position: [0.40, 0.50, 0.05]
  - id: coasters-1
    category: coaster
    quantity: stack
    position: [0.38, 0.10, 0.02]
  - id: phone-1
    category: phone
    brand: samsung
    position: [-0.45, 0.10, 0.01]
