name: r4b-containers-bathroom
batch: "reading-r4b"
style: "containers"
description: >
  Bathroom counter. A wicker basket on the left with three rolled-up hand towels in
  it, two grey and one white. A cup holding a razor and a comb. Cotton buds in a
  little round pot with its lid on. Next to the sink a bottle of shampoo and a
  bottle of conditioner, and a soap pump that's nearly empty. Plus my washbag,
  zipped up, with all my travel bits inside.
requests:
  - text: the white towel
    targets: [towel-3]
  - text: a hand towel
    targets: [towel-1, towel-2, towel-3]
  - text: the comb
    targets: [comb-1]
  - text: cotton buds
    targets: [pot-1]
  - text: the conditioner
    targets: [bottle-2]
  - text: my washbag
    targets: [washbag-1]
  - text: a toothbrush
    targets: []
objects:
  - {id: basket-1, category: basket, material: wicker, position: [-0.45, 0.45, 0.08]}
  - {id: towel-1, category: towel, kind: hand, color: grey, state: rolled, in: basket-1, position: [-0.48, 0.45, 0.06]}
  - {id: towel-2, category: towel, kind: hand, color: grey, state: rolled, in: basket-1, position: [-0.45, 0.45, 0.06]}
  - {id: towel-3, category: towel, kind: hand, color: white, state: rolled, in: basket-1, position: [-0.42, 0.45, 0.06]}
  - {id: cup-1, category: cup, position: [-0.20, 0.55, 0.05]}
  - {id: razor-1, category: razor, in: cup-1, position: [-0.21, 0.55, 0.09]}
  - {id: comb-1, category: comb, in: cup-1, position: [-0.19, 0.55, 0.09]}
  - {id: pot-1, category: pot, contents: cotton buds, size: little, shape: round, position: [-0.05, 0.30, 0.03]}
  - {id: lid-1, category: lid, rests_on: pot-1, position: [-0.05, 0.30, 0.065]}
  - {id: bottle-1, category: bottle, contents: shampoo, position: [0.30, 0.60, 0.10]}
  - {id: bottle-2, category: bottle, contents: conditioner, position: [0.38, 0.60, 0.10]}
  - {id: pump-1, category: soap pump, state: nearly empty, position: [0.45, 0.45, 0.09]}
  - {id: washbag-1, category: washbag, state: zipped, contents: travel bits, position: [0.20, 0.20, 0.06]}
