name: r13b-containers-shed
batch: "reading-r13b"
style: "containers"
description: >
  Garden shed bench. A bucket with a trowel and a hand fork in it; a sack of
  compost slumped against the wall at the back; a plastic tub of slug pellets; a
  biscuit tin full of seed packets (four of them, carrots, peas, beans and
  lettuce); the watering can, filled up; and a jam jar with a ball of string in it.
requests:
  - text: the pea seeds
    targets: [packet-2]
  - text: a packet of seeds
    targets: [packet-1, packet-2, packet-3, packet-4]
  - text: the trowel
    targets: [trowel-1]
  - text: get me the compost
    targets: [sack-1]
  - text: the slug pellets
    targets: [tub-1]
  - text: something to water with
    targets: [can-1]
  - text: the string
    targets: [string-1]
objects:
  - id: bucket-1
    category: bucket
    position: [-0.45, 0.30, 0.12]
  - id: trowel-1
    category: trowel
    position: [-0.47, 0.30, 0.15]
    in: bucket-1
  - id: fork-1
    category: hand fork
    position: [-0.43, 0.30, 0.15]
    in: bucket-1
  - id: sack-1
    category: sack
    position: [-0.10, 0.70, 0.15]
    contents: compost
  - id: tub-1
    category: tub
    position: [0.10, 0.30, 0.05]
    material: plastic
    contents: slug pellets
  - id: tin-1
    category: tin
    position: [0.30, 0.40, 0.04]
    kind: biscuit
  - id: packet-1
    category: seed packet
    position: [0.27, 0.40, 0.05]
    in: tin-1
    contents: carrot seeds
  - id: packet-2
    category: seed packet
    position: [0.29, 0.40, 0.05]
    in: tin-1
    contents: pea seeds
  - id: packet-3
    category: seed packet
    position: [0.31, 0.40, 0.05]
    in: tin-1
    contents: bean seeds
  - id: packet-4
    category: seed packet
    position: [0.33, 0.40, 0.05]
    in: tin-1
    contents: lettuce seeds
  - id: can-1
    category: watering can
    position: [0.50, 0.55, 0.14]
    state: full
  - id: jar-1
    category: jar
    position: [-0.20, 0.25, 0.06]
    kind: jam
  - id: string-1
    category: string
    position: [-0.20, 0.25, 0.05]
    in: jar-1
    shape: ball
