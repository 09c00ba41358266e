name: r4b-operator-notes-shop
batch: "reading-r4b"
style: "operator-notes"
description: >
  Shop counter, my side. Till at back centre. Card reader immediately right of till,
  cable attached. Spare receipt roll right of card reader. Price gun back left.
  Front left: wire basket, 6 lemons inside. Front centre: paper bag, folded, empty.
  Front right: 2 jars of honey, 1 small, 1 large; large one nearer me. Pen on chain
  between bag and till, fixed to counter, ignore.
requests:
  - text: the big jar of honey
    targets: [jar-2]
  - text: honey
    targets: [jar-1, jar-2]
  - text: one of the lemons
    targets: [lemon-1, lemon-2, lemon-3, lemon-4, lemon-5, lemon-6]
  - text: the basket
    targets: [basket-1]
  - text: a receipt roll
    targets: [roll-1]
  - text: the price gun
    targets: [gun-1]
objects:
  - {id: till-1, category: till, position: [0.0, 0.65, 0.12]}
  - {id: reader-1, category: card reader, position: [0.25, 0.65, 0.03]}
  - {id: roll-1, category: receipt roll, state: spare, position: [0.40, 0.65, 0.03]}
  - {id: gun-1, category: price gun, position: [-0.40, 0.65, 0.05]}
  - {id: basket-1, category: basket, material: wire, position: [-0.40, 0.15, 0.06]}
  - {id: lemon-1, category: lemon, in: basket-1, position: [-0.44, 0.13, 0.04]}
  - {id: lemon-2, category: lemon, in: basket-1, position: [-0.40, 0.13, 0.04]}
  - {id: lemon-3, category: lemon, in: basket-1, position: [-0.36, 0.13, 0.04]}
  - {id: lemon-4, category: lemon, in: basket-1, position: [-0.44, 0.17, 0.04]}
  - {id: lemon-5, category: lemon, in: basket-1, position: [-0.40, 0.17, 0.04]}
  - {id: lemon-6, category: lemon, in: basket-1, position: [-0.36, 0.17, 0.04]}
  - {id: bag-1, category: bag, material: paper, state: empty, fold: folded, position: [0.0, 0.15, 0.005]}
  - {id: jar-1, category: jar, contents: honey, size: 1, position: [0.40, 0.25, 0.05]}
  - {id: jar-2, category: jar, contents: honey, size: 2, position: [0.38, 0.12, 0.07]}
  - {id: pen-1, category: pen, state: on chain, position: [0.05, 0.42, 0.01]}
