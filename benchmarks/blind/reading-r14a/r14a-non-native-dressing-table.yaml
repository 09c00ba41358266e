name: r14a-non-native-dressing-table
batch: "reading-r14a"
style: "non-native"
description: >
  This is my dressing table in bedroom. Small mirror is standing at back in
  middle. Left from it is perfume, glass bottle, and two lipstick - one is
  red, other one is more into pink. Hairbrush is lying in front. The box for
  jewellery is open and inside of it are one ring and two earring, they are
  a pair, silver. Also black hair clip, I think is near the brush.
requests:
  - text: a lipstick
    targets: [lipstick-1, lipstick-2]
  - text: the pinker lipstick
    targets: [lipstick-2]
  - text: an earring
    targets: [earring-1, earring-2]
  - text: the ring
    targets: [ring-1]
  - text: my perfume
    targets: [bottle-1]
  - text: the hair clip
    targets: [clip-1]
objects:
  - id: mirror-1
    category: mirror
    position: [0.0, 0.40, 0.15]
    size: small
  - id: bottle-1
    category: bottle
    position: [-0.25, 0.40, 0.06]
    contents: perfume
    material: glass
  - id: lipstick-1
    category: lipstick
    position: [-0.35, 0.35, 0.035]
    color: red
  - id: lipstick-2
    category: lipstick
    position: [-0.32, 0.30, 0.035]
    color: pink
  - id: hairbrush-1
    category: hairbrush
    position: [0.0, 0.12, 0.02]
  - id: box-1
    category: jewellery box
    position: [0.28, 0.30, 0.04]
    state: open
  - id: ring-1
    category: ring
    position: [0.26, 0.30, 0.02]
    in: box-1
  - id: earring-1
    category: earring
    position: [0.29, 0.31, 0.02]
    in: box-1
    color: silver
  - id: earring-2
    category: earring
    position: [0.30, 0.29, 0.02]
    in: box-1
    color: silver
  - id: clip-1
    category: hair clip
    position: [0.10, 0.14, 0.01]
    color: black
