name: r8a-containers-bathroom
batch: "reading-r8a"
style: "containers"
description: >
  On the little table by the bathroom sink: a toothbrush cup with two toothbrushes in it, one green
  and one purple. A bar of soap in a soap dish. A wicker basket holding three rolled-up hand towels.
  A jar of cotton balls, a bottle of shampoo, and a small zipped wash bag with a razor and nail
  clippers inside.
requests:
  - text: the purple toothbrush
    targets: [toothbrush-2]
  - text: a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: could you pass me a towel
    targets: [towel-1, towel-2, towel-3]
  - text: the soap
    targets: [soap-1]
  - text: the nail clippers
    targets: [clippers-1]
  - text: shampoo
    targets: [bottle-1]
objects:
  - {id: cup-1, category: cup, position: [-0.25, 0.40, 0.05], kind: toothbrush}
  - {id: toothbrush-1, category: toothbrush, position: [-0.26, 0.40, 0.10], in: cup-1, color: green}
  - {id: toothbrush-2, category: toothbrush, position: [-0.24, 0.40, 0.10], in: cup-1, color: purple}
  - {id: soap-dish-1, category: soap dish, position: [-0.05, 0.40, 0.01]}
  - {id: soap-1, category: soap, position: [-0.05, 0.40, 0.025], in: soap-dish-1, kind: bar}
  - {id: basket-1, category: basket, position: [0.25, 0.50, 0.07], material: wicker}
  - {id: towel-1, category: towel, position: [0.20, 0.50, 0.05], in: basket-1, kind: hand, state: rolled-up}
  - {id: towel-2, category: towel, position: [0.25, 0.50, 0.05], in: basket-1, kind: hand, state: rolled-up}
  - {id: towel-3, category: towel, position: [0.30, 0.50, 0.05], in: basket-1, kind: hand, state: rolled-up}
  - {id: jar-1, category: jar, position: [0.00, 0.20, 0.05], contents: cotton balls}
  - {id: bottle-1, category: bottle, position: [0.15, 0.20, 0.09], contents: shampoo}
  - {id: bag-1, category: wash bag, position: [0.35, 0.20, 0.04], size: small, state: zipped}
  - {id: razor-1, category: razor, position: [0.33, 0.20, 0.03], in: bag-1}
  - {id: clippers-1, category: nail clippers, position: [0.37, 0.20, 0.03], in: bag-1}
