name: r6a-chatty-prose-garage
batch: "reading-r6a"
style: "chatty-prose"
description: >
  So this is my dad's workbench out in the garage, and I should warn you he's been "fixing" the
  lawnmower since about March, so it's a bit of a state. The lawnmower itself is on the floor,
  thank goodness. At the back on the left there's his red toolbox, shut, and he's left his hammer
  lying on top of it like he always does. There's an old coffee tin full of screws in the middle
  that he refuses to throw out because it was Granddad's. Two screwdrivers are down at the front on
  the right - the big flathead with the yellow handle, and a little Phillips one that I'm pretty
  sure is actually mine. Next to the tin is a roll of duct tape, and a bit in front of that there's
  a cracked spark plug, which I believe is the whole reason for this saga. And his reading glasses
  are sitting on an oily rag at the front left, so please be careful with those or I will never
  hear the end of it.
requests:
  - text: "hand me a screwdriver"
    targets: [sd-1, sd-2]
  - text: "the Phillips"
    targets: [sd-2]
  - text: "the one with the yellow handle"
    targets: [sd-1]
  - text: "get me the toolbox"
    targets: [toolbox-1]
  - text: "Dad's glasses"
    targets: [glasses-1]
  - text: "the screws"
    targets: [tin-1]
objects:
  - id: toolbox-1
    category: toolbox
    position: [-0.35, 0.6, 0.1]
    color: red
    state: shut
  - id: hammer-1
    category: hammer
    position: [-0.35, 0.6, 0.22]
    rests_on: toolbox-1
  - id: tin-1
    category: tin
    position: [0.0, 0.45, 0.07]
    kind: coffee
    contents: screws
    age: old
  - id: sd-1
    category: screwdriver
    position: [0.3, 0.15, 0.015]
    kind: flathead
    handle: yellow
    size: 2
  - id: sd-2
    category: screwdriver
    position: [0.42, 0.18, 0.01]
    kind: phillips
    size: 1
  - id: tape-1
    category: duct tape
    position: [0.14, 0.45, 0.025]
  - id: plug-1
    category: spark plug
    position: [0.14, 0.3, 0.01]
    state: cracked
  - id: rag-1
    category: rag
    position: [-0.35, 0.15, 0.005]
    state: oily
  - id: glasses-1
    category: glasses
    position: [-0.35, 0.15, 0.02]
    rests_on: rag-1
    kind: reading
