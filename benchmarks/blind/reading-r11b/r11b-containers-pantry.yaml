name: r11b-containers-pantry
batch: "reading-r11b"
style: "containers"
description: >
  Kitchen table, the bit by the window. A jar of honey, and a jar of strawberry jam with
  the lid off. The fruit bowl has two apples and a pear in it. There's a paper bag of flour,
  folded over at the top, and the teapot with its lid on. At the end there's a wicker
  basket, and inside it a box of matches and a white candle.
requests:
  - text: pass the honey
    targets: [jar-1]
  - text: a jar
    targets: [jar-1, jar-2]
  - text: a piece of fruit
    targets: [apple-1, apple-2, pear-1]
  - text: bring the teapot over
    targets: [teapot-1]
  - text: the matches
    targets: [box-1]
  - text: an apple
    targets: [apple-1, apple-2]
  - text: the basket
    targets: [basket-1]
objects:
  - {id: jar-1, category: jar, position: [-0.45, 0.4, 0.06], contents: honey}
  - {id: jar-2, category: jar, position: [-0.35, 0.4, 0.06], contents: jam, flavor: strawberry, state: lid off}
  - {id: bowl-1, category: bowl, position: [0.0, 0.45, 0.05], kind: fruit bowl}
  - {id: apple-1, category: apple, position: [-0.03, 0.44, 0.06], in: bowl-1}
  - {id: apple-2, category: apple, position: [0.03, 0.46, 0.06], in: bowl-1}
  - {id: pear-1, category: pear, position: [0.0, 0.41, 0.07], in: bowl-1}
  - {id: bag-1, category: bag, position: [0.3, 0.45, 0.1], material: paper, contents: flour, state: folded over}
  - {id: teapot-1, category: teapot, position: [0.2, 0.2, 0.08]}
  - {id: lid-1, category: lid, position: [0.2, 0.2, 0.165], rests_on: teapot-1}
  - {id: basket-1, category: basket, position: [0.6, 0.3, 0.06], material: wicker}
  - {id: box-1, category: box, position: [0.57, 0.3, 0.03], in: basket-1, contents: matches}
  - {id: candle-1, category: candle, position: [0.63, 0.3, 0.05], in: basket-1, color: white}
