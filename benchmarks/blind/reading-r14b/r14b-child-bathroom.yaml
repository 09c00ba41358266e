name: r14b-child-bathroom
batch: "reading-r14b"
style: "child"
description: >-
  By the sink there is a cup and the toothbrushes are in it. Mine is the one
  with the shark on it. Daddys toothbrush is just plain blue, boring. The
  toothpaste is the bubble gum kind. There is a rubber duck thats yellow and a
  littler red duck and the little one is sitting on top of the big one like a
  hat. Also there is soap that smells like lemons.
requests:
  - text: the shark toothbrush
    targets: [toothbrush-1]
  - text: the little duck
    targets: [duck-2]
  - text: the yellow duck
    targets: [duck-1]
  - text: a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: the lemon soap
    targets: [soap-1]
  - text: toothpaste
    targets: [toothpaste-1]
objects:
  - id: cup-1
    category: cup
    position: [-0.20, 0.40, 0.05]
  - id: toothbrush-1
    category: toothbrush
    position: [-0.21, 0.40, 0.10]
    in: cup-1
    pattern: shark
    owner: me
  - id: toothbrush-2
    category: toothbrush
    position: [-0.19, 0.40, 0.10]
    in: cup-1
    color: blue
    owner: daddy
  - id: toothpaste-1
    category: toothpaste
    position: [-0.05, 0.30, 0.02]
    flavor: bubble gum
  - id: duck-1
    category: rubber duck
    position: [0.20, 0.30, 0.04]
    color: yellow
    size: 2
  - id: duck-2
    category: rubber duck
    position: [0.20, 0.30, 0.10]
    rests_on: duck-1
    color: red
    size: 1
  - id: soap-1
    category: soap
    position: [0.35, 0.45, 0.015]
    scent: lemon
