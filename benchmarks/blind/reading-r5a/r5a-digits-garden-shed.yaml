name: r5a-digits-garden-shed
batch: "reading-r5a"
style: "digits"
description: >
  On the potting bench in the shed: 2 pairs of gloves (1 green pair, 1 flowery
  pair), 3 seed packets - 2 carrots, 1 runner beans - a trowel, a couple of
  plant labels, a paper bag with 5 tulip bulbs in it and 1 ball of twine.
requests:
  - text: a green glove
    targets: [glove-1, glove-2]
  - text: pass me a glove
    targets: [glove-1, glove-2, glove-3, glove-4]
  - text: the runner bean seeds
    targets: [packet-3]
  - text: a packet of carrot seeds
    targets: [packet-1, packet-2]
  - text: one tulip bulb
    targets: [bulb-1, bulb-2, bulb-3, bulb-4, bulb-5]
  - text: the trowel
    targets: [trowel-1]
  - text: a plant label
    targets: [label-1, label-2]
objects:
  - {id: glove-1, category: glove, position: [-0.45, 0.30, 0.01], color: green}
  - {id: glove-2, category: glove, position: [-0.40, 0.32, 0.01], color: green}
  - {id: glove-3, category: glove, position: [-0.30, 0.30, 0.01], pattern: flowery}
  - {id: glove-4, category: glove, position: [-0.25, 0.32, 0.01], pattern: flowery}
  - {id: packet-1, category: seed packet, position: [0.00, 0.15, 0.003], contents: carrot seeds}
  - {id: packet-2, category: seed packet, position: [0.08, 0.15, 0.003], contents: carrot seeds}
  - {id: packet-3, category: seed packet, position: [0.16, 0.15, 0.003], contents: runner bean seeds}
  - {id: trowel-1, category: trowel, position: [0.35, 0.15, 0.02]}
  - {id: label-1, category: plant label, position: [0.00, 0.35, 0.002]}
  - {id: label-2, category: plant label, position: [0.04, 0.36, 0.002]}
  - {id: bag-1, category: paper bag, position: [0.30, 0.50, 0.06]}
  - {id: bulb-1, category: bulb, position: [0.28, 0.49, 0.03], in: bag-1, kind: tulip}
  - {id: bulb-2, category: bulb, position: [0.32, 0.49, 0.03], in: bag-1, kind: tulip}
  - {id: bulb-3, category: bulb, position: [0.30, 0.52, 0.03], in: bag-1, kind: tulip}
  - {id: bulb-4, category: bulb, position: [0.28, 0.52, 0.05], in: bag-1, kind: tulip}
  - {id: bulb-5, category: bulb, position: [0.32, 0.51, 0.05], in: bag-1, kind: tulip}
  - {id: twine-1, category: twine, position: [-0.20, 0.60, 0.04]}
