name: r12a-chatty-prose-workshop
batch: "reading-r12a"
style: "chatty-prose"
description: >
  So this is my dad's workbench out in the garage. He's been "fixing" the
  lawnmower for about three weeks now, which my mum finds absolutely
  hilarious, and the bench has sort of filled up while he's at it. At the back
  there's his red toolbox with the lid flipped open, and just in front of that
  a yellow cordless drill, which he claims is a posh brand but honestly I think
  it's a cheap copy off the market. He's got two screwdrivers lying side by
  side, a big flathead one and a tiny Phillips one he uses on his glasses. On
  the right there's an old jam jar full of loose screws, and next to it the
  tape measure he swore blind he'd lost last month, which was sitting there the
  whole time. Then there's a greasy rag, his safety goggles, and, weirdly, a
  cold cup of tea he made this morning and forgot about. That's about it apart
  from a lot of sawdust.
requests:
  - text: get me the little screwdriver
    targets: [screwdriver-2]
  - text: pass me a screwdriver
    targets: [screwdriver-1, screwdriver-2]
  - text: the jar of screws
    targets: [jar-1]
  - text: can you hand me the drill
    targets: [drill-1]
  - text: chuck me the hammer
    targets: []
  - text: the safety goggles please
    targets: [goggles-1]
objects:
  - id: toolbox-1
    category: toolbox
    position: [-0.2, 0.65, 0.12]
    color: red
    state: open
  - id: drill-1
    category: drill
    position: [-0.2, 0.4, 0.06]
    color: yellow
    kind: cordless
  - id: screwdriver-1
    category: screwdriver
    position: [0.1, 0.2, 0.015]
    kind: flathead
    size: 2
  - id: screwdriver-2
    category: screwdriver
    position: [0.14, 0.2, 0.008]
    kind: phillips
    size: 1
  - id: jar-1
    category: jar
    position: [0.45, 0.4, 0.06]
    kind: jam jar
    contents: screws
  - id: tape-1
    category: tape measure
    position: [0.5, 0.28, 0.03]
  - id: rag-1
    category: rag
    position: [-0.45, 0.2, 0.01]
    state: greasy
  - id: goggles-1
    category: safety goggles
    position: [-0.35, 0.12, 0.03]
  - id: cup-1
    category: cup
    position: [0.3, 0.6, 0.05]
    contents: tea
    state: cold
