name: r6b-containers-picnic-table
batch: "reading-r6b"
style: "containers"
description: >
  Out on the garden picnic table: a cool bag with four cans of lemonade in it, a
  plastic tub of strawberries with its lid lying next to it, a thermos of
  coffee, and a basket holding two bread rolls and a butter knife. There's also
  a bowl of crisps in the middle and an old jam jar with a tealight candle in
  it.
requests:
  - text: a can of lemonade
    targets: [can-1, can-2, can-3, can-4]
  - text: the strawberries
    targets: [tub-1]
  - text: the lid
    targets: [lid-1]
  - text: a bread roll
    targets: [roll-1, roll-2]
  - text: the candle
    targets: [candle-1]
  - text: some coffee
    targets: [thermos-1]
  - text: something to eat
    targets: [tub-1, roll-1, roll-2, bowl-1]
objects:
  - id: coolbag-1
    category: cool bag
    position: [-0.45, 0.45, 0.12]
  - id: can-1
    category: can
    position: [-0.48, 0.42, 0.06]
    in: coolbag-1
    contents: lemonade
  - id: can-2
    category: can
    position: [-0.42, 0.42, 0.06]
    in: coolbag-1
    contents: lemonade
  - id: can-3
    category: can
    position: [-0.48, 0.48, 0.06]
    in: coolbag-1
    contents: lemonade
  - id: can-4
    category: can
    position: [-0.42, 0.48, 0.06]
    in: coolbag-1
    contents: lemonade
  - id: tub-1
    category: tub
    position: [-0.15, 0.20, 0.04]
    material: plastic
    contents: strawberries
  - id: lid-1
    category: lid
    position: [-0.05, 0.20, 0.005]
  - id: thermos-1
    category: thermos
    position: [0.20, 0.55, 0.13]
    contents: coffee
  - id: basket-1
    category: basket
    position: [0.40, 0.30, 0.08]
  - id: roll-1
    category: bread roll
    position: [0.37, 0.30, 0.05]
    in: basket-1
  - id: roll-2
    category: bread roll
    position: [0.43, 0.30, 0.05]
    in: basket-1
  - id: knife-1
    category: butter knife
    position: [0.40, 0.27, 0.03]
    in: basket-1
  - id: bowl-1
    category: bowl
    position: [0.00, 0.40, 0.04]
    contents: crisps
  - id: jar-1
    category: jam jar
    position: [0.10, 0.15, 0.05]
    state: old
  - id: candle-1
    category: candle
    kind: tealight
    position: [0.10, 0.15, 0.02]
    in: jar-1
