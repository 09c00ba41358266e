name: r9a-chatty-prose-craft
batch: "reading-r9a"
style: "chatty-prose"
description: >
  My daughter and I spent the whole Sunday afternoon on the craft table making birthday cards for her
  grandad, so it's covered. There are glue sticks everywhere — well, two of them, one without its
  cap, which is going to dry out, typical. The good scissors, the orange-handled ones, are near me on
  the right, and the little safety scissors she uses are over on the left. A jam jar of water with
  the paintbrushes standing in it, three brushes I think, and the water's gone all murky brown.
  There's a stack of coloured card at the back, pink on the bottom, then yellow, then a sheet of
  blue on top. And the glitter tube — silver — which I'm honestly scared to touch.
requests:
  - text: the orange scissors
    targets: [scissors-1]
  - text: scissors
    targets: [scissors-1, scissors-2]
  - text: the glue stick that still has its cap
    targets: [glue-1]
  - text: a paintbrush
    targets: [brush-1, brush-2, brush-3]
  - text: the yellow card
    targets: [card-2]
  - text: the glitter
    targets: [glitter-1]
objects:
  - id: glue-1
    category: glue stick
    position: [0.05, 0.20, 0.02]
  - id: glue-2
    category: glue stick
    position: [0.12, 0.22, 0.02]
    state: no cap
  - id: scissors-1
    category: scissors
    position: [0.40, 0.10, 0.01]
    color: orange
    kind: good
  - id: scissors-2
    category: scissors
    position: [-0.40, 0.15, 0.01]
    kind: safety
  - id: jar-1
    category: jam jar
    position: [-0.10, 0.35, 0.06]
    contents: murky water
  - id: brush-1
    category: paintbrush
    position: [-0.11, 0.35, 0.10]
    in: jar-1
  - id: brush-2
    category: paintbrush
    position: [-0.09, 0.35, 0.10]
    in: jar-1
  - id: brush-3
    category: paintbrush
    position: [-0.10, 0.36, 0.10]
    in: jar-1
  - id: card-1
    category: card
    position: [0.15, 0.55, 0.002]
    color: pink
  - id: card-2
    category: card
    position: [0.15, 0.55, 0.004]
    rests_on: card-1
    color: yellow
  - id: card-3
    category: card
    position: [0.15, 0.55, 0.006]
    rests_on: card-2
    color: blue
  - id: glitter-1
    category: glitter tube
    position: [0.25, 0.30, 0.02]
    color: silver
