name: r4b-digits-shed
batch: "reading-r4b"
style: "digits"
description: >
  Potting bench in the shed: 3 small terracotta pots, 1 big plastic pot, a pair of
  secateurs, 2 bags of compost, a dozen seed packets in an old shoebox, a couple of
  trowels and 1 green watering can.
requests:
  - text: a seed packet
    targets: [packet-1, packet-2, packet-3, packet-4, packet-5, packet-6, packet-7, packet-8, packet-9, packet-10, packet-11, packet-12]
  - text: the plastic pot
    targets: [pot-4]
  - text: one of the terracotta pots
    targets: [pot-1, pot-2, pot-3]
  - text: the secateurs
    targets: [secateurs-1]
  - text: a bag of compost
    targets: [bag-1, bag-2]
  - text: a trowel
    targets: [trowel-1, trowel-2]
  - text: the watering can
    targets: [can-1]
objects:
  - {id: pot-1, category: pot, size: 1, material: terracotta, position: [-0.50, 0.60, 0.05]}
  - {id: pot-2, category: pot, size: 1, material: terracotta, position: [-0.40, 0.60, 0.05]}
  - {id: pot-3, category: pot, size: 1, material: terracotta, position: [-0.30, 0.60, 0.05]}
  - {id: pot-4, category: pot, size: 2, material: plastic, position: [-0.05, 0.62, 0.10]}
  - {id: secateurs-1, category: secateurs, position: [0.15, 0.20, 0.01]}
  - {id: bag-1, category: bag, contents: compost, position: [0.40, 0.55, 0.10]}
  - {id: bag-2, category: bag, contents: compost, position: [0.45, 0.30, 0.10]}
  - {id: box-1, category: shoebox, state: old, position: [-0.25, 0.25, 0.05]}
  - {id: packet-1, category: seed packet, in: box-1, position: [-0.308, 0.25, 0.05]}
  - {id: packet-2, category: seed packet, in: box-1, position: [-0.296, 0.25, 0.05]}
  - {id: packet-3, category: seed packet, in: box-1, position: [-0.284, 0.25, 0.05]}
  - {id: packet-4, category: seed packet, in: box-1, position: [-0.272, 0.25, 0.05]}
  - {id: packet-5, category: seed packet, in: box-1, position: [-0.26, 0.25, 0.05]}
  - {id: packet-6, category: seed packet, in: box-1, position: [-0.248, 0.25, 0.05]}
  - {id: packet-7, category: seed packet, in: box-1, position: [-0.236, 0.25, 0.05]}
  - {id: packet-8, category: seed packet, in: box-1, position: [-0.224, 0.25, 0.05]}
  - {id: packet-9, category: seed packet, in: box-1, position: [-0.212, 0.25, 0.05]}
  - {id: packet-10, category: seed packet, in: box-1, position: [-0.2, 0.25, 0.05]}
  - {id: packet-11, category: seed packet, in: box-1, position: [-0.188, 0.25, 0.05]}
  - {id: packet-12, category: seed packet, in: box-1, position: [-0.176, 0.25, 0.05]}
  - {id: trowel-1, category: trowel, position: [0.05, 0.12, 0.02]}
  - {id: trowel-2, category: trowel, position: [0.12, 0.10, 0.02]}
  - {id: can-1, category: watering can, color: green, position: [0.30, 0.70, 0.12]}
