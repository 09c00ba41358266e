name: r13b-stacks-piles-office
batch: "reading-r13b"
style: "stacks-piles"
description: >
  Two piles on my desk and a little tower. The left pile, bottom to top: a red ring
  binder, a thick dictionary, a paperback, and my coffee mug sitting on the very
  top of it all. The right pile is only folders, three of them, a green one at the
  bottom and two orange ones above it. Between the piles is a tower of four sticky
  note pads, all yellow except the top one, which is pink.
requests:
  - text: the dictionary
    targets: [dict-1]
  - text: the red binder
    targets: [binder-1]
  - text: an orange folder
    targets: [folder-2, folder-3]
  - text: the pink sticky notes
    targets: [pad-4]
  - text: a pad of yellow sticky notes
    targets: [pad-1, pad-2, pad-3]
  - text: my mug
    targets: [mug-1]
  - text: the paperback
    targets: [book-1]
objects:
  - id: binder-1
    category: ring binder
    position: [-0.40, 0.40, 0.03]
    color: red
  - id: dict-1
    category: dictionary
    position: [-0.40, 0.40, 0.09]
    rests_on: binder-1
    thickness: thick
  - id: book-1
    category: book
    position: [-0.40, 0.40, 0.135]
    rests_on: dict-1
    kind: paperback
  - id: mug-1
    category: mug
    position: [-0.40, 0.40, 0.20]
    rests_on: book-1
    kind: coffee
  - id: folder-1
    category: folder
    position: [0.40, 0.40, 0.005]
    color: green
  - id: folder-2
    category: folder
    position: [0.40, 0.40, 0.015]
    rests_on: folder-1
    color: orange
  - id: folder-3
    category: folder
    position: [0.40, 0.40, 0.025]
    rests_on: folder-2
    color: orange
  - id: pad-1
    category: sticky note pad
    position: [0.00, 0.40, 0.01]
    color: yellow
  - id: pad-2
    category: sticky note pad
    position: [0.00, 0.40, 0.03]
    rests_on: pad-1
    color: yellow
  - id: pad-3
    category: sticky note pad
    position: [0.00, 0.40, 0.05]
    rests_on: pad-2
    color: yellow
  - id: pad-4
    category: sticky note pad
    position: [0.00, 0.40, 0.07]
    rests_on: pad-3
    color: pink
