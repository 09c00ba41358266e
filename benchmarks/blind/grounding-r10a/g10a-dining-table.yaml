name: g10a-dining-table
batch: "grounding-r10a"
description: >
  The dining table after dinner: a short glass of red wine, a tall glass of
  water that Dad just filled, a bottle of Heinz ketchup, a salt shaker, a
  pepper grinder, a bowl of mashed potatoes, a dirty plate with a fork on it,
  a clean plate, a basket with three dinner rolls, and a lit candle.
requests:
  - text: Pass me the one Dad just filled up.
    kind: reference
    targets: [glass-2]
  - text: Is there anything alcoholic left?
    kind: property
    targets: [glass-1]
  - text: Could you pass the seasoning?
    kind: category
    targets: [shaker-1, grinder-1]
  - text: Heinz, please.
    kind: brand
    targets: [bottle-1]
  - text: These potatoes are way too bland.
    kind: need
    targets: [shaker-1, grinder-1]
    why: salt or pepper would fix bland potatoes
  - text: I need a plate, not the dirty one.
    kind: negation
    targets: [plate-2]
  - text: The matches are gone. I need something to light the other candles from.
    kind: use
    targets: [candle-1]
    why: the lit candle can light the others
  - text: A roll or some potatoes, I'm still hungry.
    kind: alternative
    targets: [roll-1, roll-2, roll-3, bowl-1]
objects:
  - id: glass-1
    category: glass
    contents: red wine
    size: 1
    position: [-0.30, 0.35, 0.05]
  - id: glass-2
    category: glass
    contents: water
    size: 2
    position: [-0.22, 0.38, 0.08]
  - id: bottle-1
    category: bottle
    brand: heinz
    contents: ketchup
    position: [0.00, 0.50, 0.10]
  - id: shaker-1
    category: salt shaker
    position: [0.08, 0.48, 0.05]
  - id: grinder-1
    category: pepper grinder
    position: [0.13, 0.48, 0.08]
  - id: bowl-1
    category: bowl
    contents: mashed potatoes
    position: [0.20, 0.35, 0.05]
  - id: plate-1
    category: plate
    state: dirty
    position: [-0.10, 0.15, 0.01]
  - id: fork-1
    category: fork
    rests_on: plate-1
    position: [-0.10, 0.15, 0.02]
  - id: plate-2
    category: plate
    state: clean
    position: [0.35, 0.15, 0.01]
  - id: basket-1
    category: basket
    position: [0.40, 0.45, 0.04]
  - id: roll-1
    category: dinner roll
    in: basket-1
    position: [0.38, 0.44, 0.05]
  - id: roll-2
    category: dinner roll
    in: basket-1
    position: [0.42, 0.44, 0.05]
  - id: roll-3
    category: dinner roll
    in: basket-1
    position: [0.40, 0.47, 0.05]
  - id: candle-1
    category: candle
    state: lit
    position: [0.00, 0.62, 0.10]
