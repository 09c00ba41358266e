name: g7b-coffee-table
batch: "grounding-r7b"
description: >
  A living-room coffee table. There is a black TV remote and a small silver
  soundbar remote, a magazine, a vanilla-scented Yankee Candle, a mug of hot
  chocolate sitting on a coaster, a bowl of popcorn, a box of Lindt truffles, a
  Bic lighter and an Xbox controller.
requests:
  - text: "Something to light the candle with."
    kind: use
    targets: [lighter-1]
  - text: "Hand me the Bic."
    kind: brand
    targets: [lighter-1]
    why: "The Bic here is the lighter; there is no pen."
  - text: "Where's a remote?"
    kind: category
    targets: [remote-1, remote-2]
  - text: "The remote for the telly, not the little silver one."
    kind: combined
    targets: [remote-1]
  - text: "I'm bored out of my mind. Fancy a game?"
    kind: need
    targets: [controller-1]
  - text: "Something that smells nice."
    kind: property
    targets: [candle-1]
    why: "The scented candle is the thing meant for its smell."
  - text: "Popcorn or chocolate, I'm craving one or the other."
    kind: alternative
    targets: [bowl-1, box-1, mug-1]
    why: "The hot chocolate counts as chocolate too."
  - text: "The thing my mug is sitting on. I need it for my glass."
    kind: reference
    targets: [coaster-1]
objects:
  - id: remote-1
    category: remote
    type: tv
    color: black
    position: [-0.40, 0.20, 0.01]
  - id: remote-2
    category: remote
    type: soundbar
    color: silver
    position: [-0.32, 0.22, 0.01]
  - id: magazine-1
    category: magazine
    position: [-0.15, 0.40, 0.003]
  - id: candle-1
    category: candle
    brand: yankee candle
    scent: vanilla
    position: [0.00, 0.50, 0.06]
  - id: coaster-1
    category: coaster
    position: [0.20, 0.20, 0.003]
  - id: mug-1
    category: mug
    contents: hot chocolate
    state: hot
    rests_on: coaster-1
    position: [0.20, 0.20, 0.055]
  - id: bowl-1
    category: bowl
    contents: popcorn
    position: [0.05, 0.25, 0.05]
  - id: box-1
    category: box
    brand: lindt
    contents: chocolate truffles
    position: [0.35, 0.40, 0.03]
  - id: lighter-1
    category: lighter
    brand: bic
    position: [0.10, 0.48, 0.01]
  - id: controller-1
    category: game controller
    brand: xbox
    position: [0.45, 0.20, 0.03]
