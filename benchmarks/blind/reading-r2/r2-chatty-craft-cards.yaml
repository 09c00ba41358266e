name: "r2-chatty-craft-cards"
batch: "reading-r2"
style: "chatty-prose"
description: "Right, so this is my craft table, and I'll warn you now it's the kind of organised chaos that only makes sense to me - my husband calls it the disaster zone, which is fair enough. I've been making cards for the church fair next month, about forty of them, don't ask. At the left end there are three spools of thread in a little row, white, red and gold going left to right, and next to those a pair of scissors and a glue stick. In the middle is a stack of card, well, three sheets of it, pale blue at the bottom, then pink, then cream on top, with a ruler lying along the front of them. Behind the card there are two paintbrushes, a thin one and a fat one, and a little pot of water for rinsing them. On the right there's a jar of buttons, which I've been collecting forever - my mum started it really - and a tin of glitter that I'd rather nobody opened indoors, because once it's out, it's out for good. Oh, and a mug of coffee I completely forgot about, at the back on the right."
requests:
  - text: "the red thread"
    targets: ["spool-2"]
  - text: "the sheet of card on top"
    targets: ["card-3"]
  - text: "a paintbrush"
    targets: ["brush-1", "brush-2"]
  - text: "the glitter"
    targets: ["tin-1"]
objects:
  - id: "spool-1"
    category: "spool"
    position: [-0.56, 0.4, 0.02]
    contents: "thread"
    color: "white"
  - id: "spool-2"
    category: "spool"
    position: [-0.48, 0.4, 0.02]
    contents: "thread"
    color: "red"
  - id: "spool-3"
    category: "spool"
    position: [-0.4, 0.4, 0.02]
    contents: "thread"
    color: "gold"
  - id: "scissors-1"
    category: "scissors"
    position: [-0.26, 0.35, 0.01]
  - id: "gluestick-1"
    category: "glue stick"
    position: [-0.15, 0.35, 0.04]
  - id: "card-1"
    category: "card"
    position: [0.05, 0.4, 0.001]
    color: "pale blue"
  - id: "card-2"
    category: "card"
    position: [0.05, 0.4, 0.002]
    rests_on: "card-1"
    color: "pink"
  - id: "card-3"
    category: "card"
    position: [0.05, 0.4, 0.003]
    rests_on: "card-2"
    color: "cream"
  - id: "ruler-1"
    category: "ruler"
    position: [0.05, 0.22, 0.003]
  - id: "brush-1"
    category: "paintbrush"
    position: [-0.02, 0.63, 0.01]
    size: 1
  - id: "brush-2"
    category: "paintbrush"
    position: [0.06, 0.63, 0.01]
    size: 2
  - id: "pot-1"
    category: "pot"
    position: [0.17, 0.63, 0.04]
    contents: "water"
  - id: "jar-1"
    category: "jar"
    position: [0.38, 0.4, 0.06]
    contents: "button"
  - id: "tin-1"
    category: "tin"
    position: [0.5, 0.4, 0.03]
    contents: "glitter"
  - id: "mug-1"
    category: "mug"
    position: [0.5, 0.72, 0.05]
    contents: "coffee"
