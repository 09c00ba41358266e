name: g8a-locker-room-bench
batch: "grounding-r8a"
description: >
  A bench in a gym locker room with a shaker bottle of chocolate protein shake,
  a bottle of blue Powerade, a bottle of Dasani water, a rolled-up white towel,
  a stick of Old Spice deodorant, a pair of earbuds, a combination padlock, a
  jump rope, a protein bar, a tube of Bengay muscle rub, and a pair of
  flip-flops.
requests:
  - text: My calves are killing me after that run.
    kind: need
    targets: [tube-1]
  - text: something with protein in it
    kind: property
    targets: [bottle-1, bar-1]
  - text: Where's my Old Spice?
    kind: brand
    targets: [deodorant-1]
  - text: Got a Gatorade?
    kind: brand
    targets: []
    why: the sports drink there is Powerade, not Gatorade
  - text: A drink. Anything except plain water.
    kind: negation
    targets: [bottle-1, bottle-2]
  - text: I need something to dry off with.
    kind: use
    targets: [towel-1]
  - text: a drink with no sugar and no flavour
    kind: combined
    targets: [bottle-3]
  - text: That lock, pass it over. I've got to lock up.
    kind: reference
    targets: [lock-1]
objects:
  - {id: bottle-1, category: shaker bottle, contents: protein shake, flavor: chocolate, position: [-0.50, 0.20, 0.10]}
  - {id: bottle-2, category: bottle, brand: powerade, contents: sports drink, color: blue, position: [-0.40, 0.22, 0.11]}
  - {id: bottle-3, category: bottle, brand: dasani, contents: water, position: [-0.30, 0.20, 0.11]}
  - {id: towel-1, category: towel, color: white, state: rolled, position: [-0.10, 0.25, 0.05]}
  - {id: deodorant-1, category: deodorant, brand: old spice, position: [0.05, 0.18, 0.05]}
  - {id: earbuds-1, category: earbuds, position: [0.12, 0.20, 0.01]}
  - {id: lock-1, category: padlock, kind: combination, position: [0.20, 0.15, 0.02]}
  - {id: rope-1, category: jump rope, position: [0.30, 0.25, 0.02]}
  - {id: bar-1, category: protein bar, position: [0.40, 0.18, 0.01]}
  - {id: tube-1, category: tube, brand: bengay, contents: muscle rub, position: [0.48, 0.22, 0.02]}
  - {id: flip-flops-1, category: flip-flops, position: [0.58, 0.25, 0.01]}
