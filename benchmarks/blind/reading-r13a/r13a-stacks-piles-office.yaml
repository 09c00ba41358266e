name: r13a-stacks-piles-office
batch: "reading-r13a"
style: "stacks-piles"
description: >
  On the left of my desk is the book pile, bottom to top: a big atlas, a blue
  hardback dictionary, then two paperbacks, and the top paperback has a coffee
  ring on the cover because my mug is sitting right on it. On the right are two
  wire trays stacked one on the other; the top tray is empty and the bottom one
  has an envelope in it. In the middle there's a little pile of three sticky
  note pads, yellow at the bottom, then pink, then yellow again.
requests:
  - text: "the dictionary"
    targets: [book-2]
  - text: "a paperback"
    targets: [book-3, book-4]
  - text: "the pink sticky notes"
    targets: [pad-2]
  - text: "a yellow pad"
    targets: [pad-1, pad-3]
  - text: "the envelope"
    targets: [envelope-1]
  - text: "my mug"
    targets: [mug-1]
objects:
  - id: book-1
    category: book
    position: [-0.40, 0.40, 0.02]
    kind: atlas
    size: big
  - id: book-2
    category: book
    position: [-0.40, 0.40, 0.06]
    rests_on: book-1
    kind: dictionary
    color: blue
    cover: hardback
  - id: book-3
    category: book
    position: [-0.40, 0.40, 0.09]
    rests_on: book-2
    kind: paperback
  - id: book-4
    category: book
    position: [-0.40, 0.40, 0.11]
    rests_on: book-3
    kind: paperback
    stain: coffee ring
  - id: mug-1
    category: mug
    position: [-0.40, 0.40, 0.17]
    rests_on: book-4
  - id: tray-1
    category: tray
    position: [0.40, 0.45, 0.03]
    material: wire
  - id: envelope-1
    category: envelope
    position: [0.40, 0.45, 0.01]
    in: tray-1
  - id: tray-2
    category: tray
    position: [0.40, 0.45, 0.09]
    rests_on: tray-1
    material: wire
    state: empty
  - id: pad-1
    category: sticky note pad
    position: [0.00, 0.30, 0.005]
    color: yellow
  - id: pad-2
    category: sticky note pad
    position: [0.00, 0.30, 0.015]
    rests_on: pad-1
    color: pink
  - id: pad-3
    category: sticky note pad
    position: [0.00, 0.30, 0.025]
    rests_on: pad-2
    color: yellow
