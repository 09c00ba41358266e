name: "r3b-chatty-prose-sewing-table"
style: "chatty-prose"
batch: "reading-r3b"
description: >
  Oh, you'll love my grandmother's old sewing table, though it's a bit of a
  mess today because I was up until midnight trying to finish the hem on my
  sister's bridesmaid dress, which is hanging in the wardrobe now, thank
  goodness. Anyway, at the back there's the pincushion shaped like a tomato,
  full of pins obviously, and to the right of it three spools of thread lined
  up left to right: a red one, a navy one and a cream one. I've got two pairs
  of scissors out, the big fabric shears on the left side and the tiny
  embroidery scissors right at the front, and please don't mix them up, my
  gran would turn in her grave if anyone cut paper with the big ones! There's
  also a yellow tape measure all curled up in the middle, and the old biscuit
  tin which is actually full of buttons, which always disappoints my nephew.
  Oh, and my cup of tea, gone stone cold, over on the right.
requests:
  - text: "could you hand me the navy thread?"
    targets: ["spool-2"]
  - text: "I need the little scissors, the embroidery ones"
    targets: ["scissors-2"]
  - text: "the tin with the buttons in it, please"
    targets: ["tin-1"]
  - text: "pass me the spool that's furthest to the right"
    targets: ["spool-3"]
  - text: "can I have a pair of scissors?"
    targets: ["scissors-1", "scissors-2"]
objects:
  - id: "pincushion-1"
    category: "pincushion"
    position: [-0.2, 0.65, 0.03]
    shape: "tomato"
    contents: "pins"
  - id: "spool-1"
    category: "spool"
    position: [0.0, 0.65, 0.025]
    contents: "thread"
    color: "red"
  - id: "spool-2"
    category: "spool"
    position: [0.08, 0.65, 0.025]
    contents: "thread"
    color: "navy"
  - id: "spool-3"
    category: "spool"
    position: [0.16, 0.65, 0.025]
    contents: "thread"
    color: "cream"
  - id: "scissors-1"
    category: "scissors"
    position: [-0.4, 0.35, 0.01]
    size: 2
    kind: "fabric shears"
  - id: "scissors-2"
    category: "scissors"
    position: [0.05, 0.1, 0.005]
    size: 1
    kind: "embroidery"
  - id: "tape-1"
    category: "tape measure"
    position: [0.0, 0.4, 0.015]
    color: "yellow"
  - id: "tin-1"
    category: "tin"
    position: [0.35, 0.6, 0.04]
    kind: "biscuit"
    contents: "buttons"
  - id: "cup-1"
    category: "cup"
    position: [0.5, 0.3, 0.05]
    contents: "tea"
    state: "cold"
