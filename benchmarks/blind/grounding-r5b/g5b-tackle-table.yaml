name: g5b-tackle-table
batch: "grounding-r5b"
description: >
  A table on the dock with an open tackle box holding a spool of fishing
  line, a pack of hooks, a red-and-white bobber and a pair of needle-nose
  pliers; beside it are a fillet knife, a tub of nightcrawlers, a fishing
  reel, a can of Coors, a bottle of sunscreen, a pair of sunglasses, and a
  thermos of iced tea.
requests:
  - text: "Hand me the bait."
    kind: category
    targets: [tub-1]
  - text: "Pass the Coors."
    kind: brand
    targets: [can-1]
  - text: "A cold drink that's not the beer."
    kind: combined
    targets: [thermos-1]
  - text: "The sun's frying the back of my neck."
    kind: need
    targets: [bottle-1]
  - text: "Something out of the tackle box, anything but the hooks."
    kind: negation
    targets: [line-1, bobber-1, pliers-1]
  - text: "What can I get this hook out of his mouth with?"
    kind: use
    targets: [pliers-1]
  - text: "Beer or tea, I'm parched."
    kind: alternative
    targets: [can-1, thermos-1]
  - text: "Where's that little float? Toss it here."
    kind: reference
    targets: [bobber-1]
objects:
  - id: box-1
    category: tackle box
    state: open
    position: [-0.20, 0.40, 0.08]
  - id: line-1
    category: spool
    contents: fishing line
    position: [-0.25, 0.40, 0.05]
    in: box-1
  - id: hooks-1
    category: pack
    contents: hooks
    position: [-0.20, 0.38, 0.04]
    in: box-1
  - id: bobber-1
    category: bobber
    color: red and white
    position: [-0.15, 0.42, 0.05]
    in: box-1
  - id: pliers-1
    category: pliers
    kind: needle-nose
    position: [-0.20, 0.44, 0.04]
    in: box-1
  - id: knife-1
    category: fillet knife
    position: [0.10, 0.20, 0.01]
  - id: tub-1
    category: tub
    contents: nightcrawlers
    position: [0.25, 0.35, 0.04]
  - id: reel-1
    category: reel
    position: [0.05, 0.50, 0.04]
  - id: can-1
    category: can
    contents: beer
    brand: coors
    position: [0.40, 0.25, 0.06]
  - id: bottle-1
    category: bottle
    contents: sunscreen
    position: [0.35, 0.55, 0.08]
  - id: sunglasses-1
    category: sunglasses
    position: [-0.40, 0.15, 0.02]
  - id: thermos-1
    category: thermos
    contents: iced tea
    state: cold
    position: [0.50, 0.45, 0.14]
