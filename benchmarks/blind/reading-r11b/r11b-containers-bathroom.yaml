name: r11b-containers-bathroom
batch: "reading-r11b"
style: "containers"
description: >
  The little table in the bathroom. A toothbrush mug with two toothbrushes in it, blue and
  pink. A soap dish with a bar of soap in it. A glass jar of cotton balls with a cork lid on
  top. A washbag, zipped shut, with my razor inside. A bottle of mouthwash. And a basket
  holding three rolled-up hand towels: white, grey and white.
requests:
  - text: the pink toothbrush
    targets: [toothbrush-2]
  - text: a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: some cotton balls
    targets: [jar-1]
  - text: my razor
    targets: [razor-1]
  - text: a white towel
    targets: [towel-1, towel-3]
  - text: the soap
    targets: [soap-1]
  - text: can you pass the shampoo
    targets: []
objects:
  - {id: mug-1, category: mug, position: [-0.3, 0.35, 0.05], kind: toothbrush mug}
  - {id: toothbrush-1, category: toothbrush, position: [-0.31, 0.35, 0.1], in: mug-1, color: blue}
  - {id: toothbrush-2, category: toothbrush, position: [-0.29, 0.35, 0.1], in: mug-1, color: pink}
  - {id: dish-1, category: soap dish, position: [-0.1, 0.2, 0.01]}
  - {id: soap-1, category: soap, position: [-0.1, 0.2, 0.025], in: dish-1}
  - {id: jar-1, category: jar, position: [0.1, 0.4, 0.06], material: glass, contents: cotton balls}
  - {id: lid-1, category: lid, position: [0.1, 0.4, 0.125], rests_on: jar-1, material: cork}
  - {id: washbag-1, category: washbag, position: [0.3, 0.2, 0.05], state: zipped}
  - {id: razor-1, category: razor, position: [0.3, 0.2, 0.04], in: washbag-1}
  - {id: bottle-1, category: bottle, position: [-0.45, 0.5, 0.1], contents: mouthwash}
  - {id: basket-1, category: basket, position: [0.4, 0.5, 0.06]}
  - {id: towel-1, category: towel, position: [0.35, 0.5, 0.06], in: basket-1, kind: hand towel, color: white, state: rolled}
  - {id: towel-2, category: towel, position: [0.4, 0.5, 0.06], in: basket-1, kind: hand towel, color: grey, state: rolled}
  - {id: towel-3, category: towel, position: [0.45, 0.5, 0.06], in: basket-1, kind: hand towel, color: white, state: rolled}
