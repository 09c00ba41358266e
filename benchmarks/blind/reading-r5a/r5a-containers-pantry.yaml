name: r5a-containers-pantry
batch: "reading-r5a"
style: "containers"
description: >
  On the pantry table: a wicker basket with four potatoes in it, a jar of
  honey, a tin of tomatoes, and a pot of soup with its lid on. There's a paper
  bag holding three apples, one green and two red. My lunchbox is there too,
  and inside it a small plastic tub of grapes.
requests:
  - text: a red apple
    targets: [apple-2, apple-3]
  - text: the green apple
    targets: [apple-1]
  - text: pass the honey
    targets: [jar-1]
  - text: I need a potato
    targets: [potato-1, potato-2, potato-3, potato-4]
  - text: the grapes
    targets: [tub-1]
  - text: the soup
    targets: [pot-1]
  - text: my lunchbox
    targets: [lunchbox-1]
objects:
  - {id: basket-1, category: basket, position: [-0.40, 0.45, 0.06], material: wicker}
  - {id: potato-1, category: potato, position: [-0.43, 0.43, 0.04], in: basket-1}
  - {id: potato-2, category: potato, position: [-0.37, 0.43, 0.04], in: basket-1}
  - {id: potato-3, category: potato, position: [-0.43, 0.48, 0.04], in: basket-1}
  - {id: potato-4, category: potato, position: [-0.37, 0.48, 0.04], in: basket-1}
  - {id: jar-1, category: jar, position: [-0.15, 0.20, 0.05], contents: honey}
  - {id: tin-1, category: tin, position: [0.00, 0.20, 0.05], contents: tomatoes}
  - {id: pot-1, category: pot, position: [0.05, 0.50, 0.08], contents: soup}
  - {id: lid-1, category: lid, position: [0.05, 0.50, 0.16], rests_on: pot-1}
  - {id: bag-1, category: paper bag, position: [0.35, 0.45, 0.08]}
  - {id: apple-1, category: apple, position: [0.33, 0.44, 0.04], in: bag-1, color: green}
  - {id: apple-2, category: apple, position: [0.37, 0.44, 0.04], in: bag-1, color: red}
  - {id: apple-3, category: apple, position: [0.35, 0.47, 0.09], in: bag-1, color: red}
  - {id: lunchbox-1, category: lunchbox, position: [0.30, 0.15, 0.04]}
  - {id: tub-1, category: tub, position: [0.30, 0.15, 0.04], in: lunchbox-1, material: plastic, contents: grapes}
