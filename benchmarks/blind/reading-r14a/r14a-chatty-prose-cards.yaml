name: r14a-chatty-prose-cards
batch: "reading-r14a"
style: "chatty-prose"
description: >
  Right, so the craft table. We've been making cards for Grandad's eightieth
  all afternoon and the kids have gone slightly feral, so bear with me. The
  finished card is propped up at the back to dry - it's still wet, so if you
  touch it, touch it gently. There's a glue stick somewhere in the middle with
  the cap off, naturally. Two pairs of scissors: the little kids' ones with
  orange handles, and my big silver ones, which nobody is supposed to be
  using but there they are. Three tubes of glitter, gold, silver and pink,
  and the pink one has lost its lid, which explains a lot about the state of
  the carpet. A pack of coloured card is on the left. And on the right
  there's an old jam jar of water with two paintbrushes standing in it, next
  to the paint palette, which I'm trying very hard not to look at.
requests:
  - text: the glitter
    targets: [tube-1, tube-2, tube-3]
  - text: pink glitter please
    targets: [tube-3]
  - text: hand me some scissors
    targets: [scissors-1, scissors-2]
  - text: the grown-up scissors, the silver ones
    targets: [scissors-2]
  - text: a paintbrush
    targets: [brush-1, brush-2]
  - text: Grandad's card
    targets: [card-1]
  - text: the glue
    targets: [glue-1]
objects:
  - id: card-1
    category: card
    position: [0.0, 0.65, 0.07]
    kind: birthday
    state: wet
  - id: glue-1
    category: glue stick
    position: [0.02, 0.38, 0.01]
    state: cap off
  - id: scissors-1
    category: scissors
    position: [-0.15, 0.22, 0.006]
    color: orange
    kind: kids
    size: 1
  - id: scissors-2
    category: scissors
    position: [0.12, 0.20, 0.006]
    color: silver
    size: 2
  - id: tube-1
    category: tube
    position: [-0.10, 0.45, 0.015]
    contents: glitter
    color: gold
  - id: tube-2
    category: tube
    position: [-0.05, 0.47, 0.015]
    contents: glitter
    color: silver
  - id: tube-3
    category: tube
    position: [0.00, 0.48, 0.015]
    contents: glitter
    color: pink
    state: lid missing
  - id: pack-1
    category: pack
    position: [-0.42, 0.35, 0.01]
    contents: coloured card
  - id: jar-1
    category: jam jar
    position: [0.40, 0.45, 0.06]
    contents: water
    age: old
  - id: brush-1
    category: paintbrush
    position: [0.39, 0.45, 0.10]
    in: jar-1
  - id: brush-2
    category: paintbrush
    position: [0.41, 0.45, 0.10]
    in: jar-1
  - id: palette-1
    category: paint palette
    position: [0.38, 0.25, 0.01]
