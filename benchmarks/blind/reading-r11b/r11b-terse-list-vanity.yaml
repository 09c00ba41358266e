name: r11b-terse-list-vanity
batch: "reading-r11b"
style: "terse-list"
description: >
  Bathroom counter. Green toothbrush, tube of toothpaste, hairbrush, black comb, razor,
  bar of soap, a bottle of shampoo and a bottle of conditioner, folded hand towel, box of tissues.
requests:
  - text: a bottle
    targets: [bottle-1, bottle-2]
  - text: the shampoo please
    targets: [bottle-1]
  - text: something to do my hair with
    targets: [hairbrush-1, comb-1]
  - text: toothpaste
    targets: [tube-1]
  - text: give me the towel
    targets: [towel-1]
  - text: pass me a tissue
    targets: [box-1]
objects:
  - {id: toothbrush-1, category: toothbrush, position: [-0.4, 0.3, 0.01], color: green}
  - {id: tube-1, category: tube, position: [-0.33, 0.28, 0.015], contents: toothpaste}
  - {id: hairbrush-1, category: hairbrush, position: [0.1, 0.2, 0.02]}
  - {id: comb-1, category: comb, position: [0.2, 0.18, 0.005], color: black}
  - {id: razor-1, category: razor, position: [-0.15, 0.15, 0.01]}
  - {id: soap-1, category: soap, position: [-0.05, 0.35, 0.015]}
  - {id: bottle-1, category: bottle, position: [0.35, 0.4, 0.1], contents: shampoo}
  - {id: bottle-2, category: bottle, position: [0.43, 0.4, 0.1], contents: conditioner}
  - {id: towel-1, category: towel, position: [0.0, 0.1, 0.02], kind: hand towel, state: folded}
  - {id: box-1, category: box, position: [-0.2, 0.45, 0.06], contents: tissues}
