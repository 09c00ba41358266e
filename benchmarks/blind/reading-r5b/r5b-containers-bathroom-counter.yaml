name: r5b-containers-bathroom-counter
batch: "reading-r5b"
style: "containers"
description: >
  Bathroom counter. A toothbrush cup with two toothbrushes in it, one pink, one
  white. A little wicker basket holding three rolled-up hand towels and a bar of
  soap. The cotton pads live in a glass jar with a cork lid. My makeup bag is
  zipped shut, and inside it are a lipstick and a mascara. And a bottle of
  shampoo at the back.
requests:
  - text: the pink toothbrush
    targets: [toothbrush-1]
  - text: a hand towel
    targets: [towel-1, towel-2, towel-3]
  - text: the soap
    targets: [soap-1]
  - text: my lipstick
    targets: [lipstick-1]
  - text: some cotton pads
    targets: [jar-1]
  - text: the wicker basket
    targets: [basket-1]
objects:
  - {id: cup-1, category: cup, position: [-0.35, 0.30, 0.05], kind: toothbrush}
  - {id: toothbrush-1, category: toothbrush, position: [-0.36, 0.30, 0.10], in: cup-1, color: pink}
  - {id: toothbrush-2, category: toothbrush, position: [-0.34, 0.30, 0.10], in: cup-1, color: white}
  - {id: basket-1, category: basket, position: [-0.05, 0.25, 0.06], material: wicker, size: little}
  - {id: towel-1, category: towel, position: [-0.09, 0.25, 0.05], in: basket-1, kind: hand, state: rolled}
  - {id: towel-2, category: towel, position: [-0.05, 0.25, 0.05], in: basket-1, kind: hand, state: rolled}
  - {id: towel-3, category: towel, position: [-0.01, 0.25, 0.05], in: basket-1, kind: hand, state: rolled}
  - {id: soap-1, category: soap, position: [-0.05, 0.22, 0.08], in: basket-1}
  - {id: jar-1, category: jar, position: [0.20, 0.30, 0.06], material: glass, contents: cotton pads, lid: cork}
  - {id: bag-1, category: makeup bag, position: [0.38, 0.15, 0.04], state: zipped}
  - {id: lipstick-1, category: lipstick, position: [0.36, 0.15, 0.03], in: bag-1}
  - {id: mascara-1, category: mascara, position: [0.40, 0.15, 0.03], in: bag-1}
  - {id: bottle-1, category: bottle, position: [0.10, 0.50, 0.10], contents: shampoo}
