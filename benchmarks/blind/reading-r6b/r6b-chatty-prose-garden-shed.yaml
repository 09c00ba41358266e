name: r6b-chatty-prose-garden-shed
batch: "reading-r6b"
style: "chatty-prose"
description: >
  My dad's potting bench in the shed is where he spends every Saturday morning,
  radio on, pretending he isn't hiding from the hoovering. Right now there's a
  green metal watering can at the left end, still dripping because he never
  empties it properly, and his old gardening gloves are draped over the top of
  it, as usual. Next to it are two terracotta pots; the one nearer the wall has
  a cracked rim, he dropped it last spring and flatly refuses to throw it out. In
  the middle he's laid out three seed packets in a row, tomatoes, then basil,
  then carrots, though between you and me I doubt the carrots will ever get
  planted. His red-handled secateurs are lying right at the front edge, which
  drives Mum mad because someone's going to catch their hand on them one day.
  There's a ball of twine and a trowel somewhere towards the back right as well.
requests:
  - text: the basil seeds
    targets: [packet-2]
  - text: hand me one of those seed packets
    targets: [packet-1, packet-2, packet-3]
  - text: the cracked pot
    targets: [pot-1]
  - text: a flower pot
    targets: [pot-1, pot-2]
  - text: his gloves
    targets: [gloves-1]
  - text: the watering can
    targets: [can-1]
  - text: the hose nozzle
    targets: []
objects:
  - id: can-1
    category: watering can
    position: [-0.50, 0.35, 0.15]
    color: green
    material: metal
    state: dripping
  - id: gloves-1
    category: gloves
    position: [-0.50, 0.35, 0.31]
    rests_on: can-1
    kind: gardening
    state: old
  - id: pot-1
    category: flower pot
    position: [-0.28, 0.55, 0.07]
    material: terracotta
    state: cracked
  - id: pot-2
    category: flower pot
    position: [-0.28, 0.28, 0.07]
    material: terracotta
  - id: packet-1
    category: seed packet
    position: [-0.08, 0.35, 0.002]
    contents: tomatoes
  - id: packet-2
    category: seed packet
    position: [0.02, 0.35, 0.002]
    contents: basil
  - id: packet-3
    category: seed packet
    position: [0.12, 0.35, 0.002]
    contents: carrots
  - id: secateurs-1
    category: secateurs
    position: [0.15, 0.05, 0.01]
    color: red
  - id: twine-1
    category: twine
    position: [0.32, 0.60, 0.04]
  - id: trowel-1
    category: trowel
    position: [0.46, 0.58, 0.02]
