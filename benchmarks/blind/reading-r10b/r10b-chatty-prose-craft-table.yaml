name: r10b-chatty-prose-craft-table
batch: "reading-r10b"
style: "chatty-prose"
description: >
  So this is my craft table, which my husband lovingly calls the disaster
  zone, and to be fair he's not wrong. I'm halfway through a scarf for my
  niece (her birthday is Saturday and I am, let's say, mildly panicking), so
  the scarf is lying at the front with both knitting needles resting across
  it where I put them down last night. The ball of red yarn rolled off to the
  right and I haven't had the heart to wind it back up. Behind that is the hot
  glue gun, unplugged, thank goodness, because the last time I left it on I
  nearly melted the tablecloth. There's a tub of buttons, all sorts, that I
  picked up at a charity shop for a pound, can you believe it. My little
  tomato pincushion is hiding somewhere near the back on the left, and a
  yellow tape measure is just dangling over the edge. And yes, there's a cup
  of tea there as well, stone cold, because I always make one and then forget
  all about it.
requests:
  - text: the red yarn, please
    targets: [yarn-1]
  - text: hand me a knitting needle
    targets: [needle-1, needle-2]
  - text: my tea
    targets: [cup-1]
  - text: pass me the glue gun
    targets: [gluegun-1]
  - text: I want to pick a button
    targets: [tub-1]
  - text: can you bring the scarf over
    targets: [scarf-1]
  - text: the tape measure
    targets: [tape-1]
objects:
  - id: scarf-1
    category: scarf
    position: [0.0, 0.15, 0.01]
    state: unfinished
  - id: needle-1
    category: knitting needle
    position: [-0.03, 0.15, 0.025]
    rests_on: scarf-1
  - id: needle-2
    category: knitting needle
    position: [0.03, 0.16, 0.025]
    rests_on: scarf-1
  - id: yarn-1
    category: yarn
    position: [0.4, 0.2, 0.05]
    color: red
    kind: ball
  - id: gluegun-1
    category: glue gun
    position: [0.35, 0.5, 0.06]
    state: unplugged
  - id: tub-1
    category: tub
    position: [0.05, 0.45, 0.04]
    contents: buttons
  - id: pincushion-1
    category: pincushion
    position: [-0.4, 0.75, 0.03]
    shape: tomato
    size: little
  - id: tape-1
    category: tape measure
    position: [-0.3, 0.03, 0.01]
    color: yellow
  - id: cup-1
    category: cup
    position: [-0.2, 0.4, 0.05]
    contents: tea
    state: cold
