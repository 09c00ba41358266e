name: r13a-chatty-prose-bedside
batch: "reading-r13a"
style: "chatty-prose"
description: >
  I'm writing this from bed so forgive the rambling. My bedside table is the
  little oak one Granddad made, and as usual it's got far too much on it. The
  lamp's at the back, obviously, and in front of it there's a glass of water I
  poured last night and never drank. My paperback is lying face down next to the
  glass - I'm about halfway through and I keep promising myself I'll finish it
  this weekend - and my reading glasses are folded on top of it. On the right
  there's a little china dish where I put my rings at night, and there are two
  rings in it right now, the gold one and the silver one with the blue stone
  that Mark gave me. There's a mug of tea too that's gone stone cold because I
  fell asleep before I'd had a sip, typical. My phone's on the left, charging.
requests:
  - text: "can you bring me my book"
    targets: [book-1]
  - text: "the silver ring"
    targets: [ring-2]
  - text: "pass me a ring"
    targets: [ring-1, ring-2]
  - text: "the glass of water"
    targets: [glass-1]
  - text: "my reading glasses"
    targets: [glasses-1]
  - text: "the TV remote"
    targets: []
objects:
  - id: lamp-1
    category: lamp
    position: [0.00, 0.35, 0.20]
  - id: glass-1
    category: glass
    position: [0.00, 0.20, 0.06]
    contents: water
  - id: book-1
    category: book
    position: [-0.10, 0.18, 0.015]
    kind: paperback
    state: face down
  - id: glasses-1
    category: reading glasses
    position: [-0.10, 0.18, 0.04]
    rests_on: book-1
    state: folded
  - id: dish-1
    category: dish
    position: [0.15, 0.15, 0.015]
    material: china
    size: little
  - id: ring-1
    category: ring
    position: [0.14, 0.15, 0.02]
    in: dish-1
    color: gold
  - id: ring-2
    category: ring
    position: [0.16, 0.16, 0.02]
    in: dish-1
    color: silver
    stone: blue
  - id: mug-1
    category: mug
    position: [0.12, 0.30, 0.05]
    contents: tea
    state: cold
  - id: phone-1
    category: phone
    position: [-0.18, 0.30, 0.01]
    state: charging
