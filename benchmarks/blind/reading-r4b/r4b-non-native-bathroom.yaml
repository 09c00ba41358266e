name: r4b-non-native-bathroom
batch: "reading-r4b"
style: "non-native"
description: >
  On the bathroom shelf near of the sink is many things. There is toothbrush blue
  and toothbrush pink, both they are in one glass. Toothpaste tube is laying beside
  of glass, the cap is open. Also is there the razor of my husband and a shaving
  foam, they are behind the glass. One small towel folded, white colour, on right
  side. Soap bar is on the soap dish in left, soap is green and smell like the apple.
  Also the hairbrush, is black, in the back.
requests:
  - text: the pink toothbrush
    targets: [toothbrush-2]
  - text: a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: the toothpaste
    targets: [tube-1]
  - text: the soap
    targets: [soap-1]
  - text: the soap dish
    targets: [dish-1]
  - text: a towel
    targets: [towel-1]
objects:
  - {id: glass-1, category: glass, position: [0.0, 0.30, 0.06]}
  - {id: toothbrush-1, category: toothbrush, color: blue, in: glass-1, position: [-0.01, 0.30, 0.10]}
  - {id: toothbrush-2, category: toothbrush, color: pink, in: glass-1, position: [0.01, 0.30, 0.10]}
  - {id: tube-1, category: tube, contents: toothpaste, state: cap open, position: [0.12, 0.28, 0.02]}
  - {id: razor-1, category: razor, owner: husband, position: [-0.05, 0.50, 0.02]}
  - {id: can-1, category: can, contents: shaving foam, position: [0.08, 0.52, 0.08]}
  - {id: towel-1, category: towel, size: small, color: white, state: folded, position: [0.40, 0.30, 0.02]}
  - {id: dish-1, category: soap dish, position: [-0.35, 0.30, 0.01]}
  - {id: soap-1, category: soap, color: green, scent: apple, rests_on: dish-1, position: [-0.35, 0.30, 0.03]}
  - {id: hairbrush-1, category: hairbrush, color: black, position: [-0.30, 0.60, 0.02]}
