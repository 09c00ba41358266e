name: g7a-potting-bench
batch: "grounding-r7a"
description: >
  A potting bench in the garden. There is a hand trowel, a pair of Felco
  pruners with red handles, a pair of floral gardening gloves, an empty
  terracotta pot, a plastic pot filled with soil, a bag of Miracle-Gro potting
  mix, a green watering can full of water, a Burpee packet of tomato seeds, a
  Burpee packet of basil seeds, a ball of twine, a spray bottle of neem oil and
  a plastic bottle of drinking water.
requests:
  - kind: category
    text: where are the seeds?
    targets: [packet-1, packet-2]
  - kind: brand
    text: could you pass me the Miracle-Gro?
    targets: [bag-1]
  - kind: use
    text: I want to cut back these dead stems
    targets: [pruners-1]
  - kind: need
    text: these seedlings look parched
    targets: [can-1, bottle-2]
    why: The watering can is the obvious choice, but the bottle of water would do.
  - kind: negation
    text: seeds, just not the tomatoes
    targets: [packet-2]
  - kind: property
    text: anything made of clay?
    targets: [pot-1]
  - kind: alternative
    text: the trowel or a little shovel, whatever you see first
    targets: [trowel-1]
  - kind: combined
    text: an empty pot that's plastic
    targets: []
    why: The plastic pot is full of soil; the empty pot is terracotta.
objects:
  - id: trowel-1
    category: trowel
    position: [-0.50, 0.20, 0.02]
  - id: pruners-1
    category: pruners
    brand: felco
    color: red
    position: [-0.35, 0.15, 0.02]
  - id: gloves-1
    category: gardening gloves
    pattern: floral
    position: [-0.20, 0.10, 0.01]
  - id: pot-1
    category: pot
    material: terracotta
    state: empty
    position: [-0.10, 0.45, 0.07]
  - id: pot-2
    category: pot
    material: plastic
    contents: soil
    position: [0.05, 0.45, 0.07]
  - id: bag-1
    category: bag
    brand: miracle-gro
    contents: potting mix
    position: [-0.40, 0.55, 0.15]
  - id: can-1
    category: watering can
    color: green
    contents: water
    position: [0.35, 0.55, 0.15]
  - id: packet-1
    category: seed packet
    brand: burpee
    contents: tomato seeds
    position: [0.10, 0.15, 0.00]
  - id: packet-2
    category: seed packet
    brand: burpee
    contents: basil seeds
    position: [0.18, 0.15, 0.00]
  - id: twine-1
    category: twine
    position: [0.25, 0.30, 0.04]
  - id: bottle-1
    category: spray bottle
    contents: neem oil
    position: [0.45, 0.30, 0.10]
  - id: bottle-2
    category: bottle
    material: plastic
    contents: water
    position: [0.55, 0.20, 0.10]
