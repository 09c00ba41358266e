name: r5a-containers-bathroom
batch: "reading-r5a"
style: "containers"
description: >
  By the sink there's a cup with two toothbrushes in it, a blue one and a pink
  one. Next to that is a wash bag, unzipped, with a razor and a little bottle
  of shampoo inside. The soap dish has a bar of soap in it, there's a jar of
  cotton balls, and at the end a basket with three rolled-up towels, two white
  and one green.
requests:
  - text: the pink toothbrush
    targets: [toothbrush-2]
  - text: a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: pass me the razor
    targets: [razor-1]
  - text: a white towel
    targets: [towel-1, towel-2]
  - text: the soap
    targets: [soap-1]
  - text: cotton balls please
    targets: [jar-1]
  - text: the wash bag
    targets: [bag-1]
objects:
  - {id: cup-1, category: cup, position: [-0.45, 0.30, 0.05]}
  - {id: toothbrush-1, category: toothbrush, position: [-0.46, 0.30, 0.10], in: cup-1, color: blue}
  - {id: toothbrush-2, category: toothbrush, position: [-0.44, 0.30, 0.10], in: cup-1, color: pink}
  - {id: bag-1, category: wash bag, position: [-0.20, 0.30, 0.05], state: unzipped}
  - {id: razor-1, category: razor, position: [-0.22, 0.30, 0.03], in: bag-1}
  - {id: bottle-1, category: bottle, position: [-0.17, 0.30, 0.04], in: bag-1, contents: shampoo}
  - {id: dish-1, category: soap dish, position: [0.05, 0.30, 0.01]}
  - {id: soap-1, category: soap, position: [0.05, 0.30, 0.025], in: dish-1}
  - {id: jar-1, category: jar, position: [0.22, 0.30, 0.05], contents: cotton balls}
  - {id: basket-1, category: basket, position: [0.45, 0.30, 0.06]}
  - {id: towel-1, category: towel, position: [0.41, 0.30, 0.05], in: basket-1, color: white, state: rolled}
  - {id: towel-2, category: towel, position: [0.45, 0.30, 0.05], in: basket-1, color: white, state: rolled}
  - {id: towel-3, category: towel, position: [0.49, 0.30, 0.05], in: basket-1, color: green, state: rolled}
