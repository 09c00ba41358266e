name: r11a-non-native-bathroom
batch: "reading-r11a"
style: "non-native"
description: >
  In bathroom on the counter near of the sink is: toothbrush blue and toothbrush pink,
  both they are standing inside one glass. Toothpaste is there also, the tube is almost
  finish. There is a soap, it is the yellow one, it lie on small plate. Shaving razor of
  my husband and the foam for shaving is next to him. Hairbrush is more in right side.
requests:
  - text: "the pink toothbrush"
    targets: [toothbrush-2]
  - text: "a toothbrush"
    targets: [toothbrush-1, toothbrush-2]
  - text: "the toothpaste"
    targets: [tube-1]
  - text: "the yellow soap"
    targets: [soap-1]
  - text: "my husband's razor"
    targets: [razor-1]
  - text: "a comb"
    targets: []
objects:
  - id: glass-1
    category: glass
    position: [-0.3, 0.4, 0.05]
  - id: toothbrush-1
    category: toothbrush
    position: [-0.31, 0.4, 0.1]
    in: glass-1
    color: blue
  - id: toothbrush-2
    category: toothbrush
    position: [-0.29, 0.41, 0.1]
    in: glass-1
    color: pink
  - id: tube-1
    category: tube
    position: [-0.15, 0.3, 0.015]
    contents: toothpaste
    state: almost finished
  - id: plate-1
    category: plate
    position: [0.0, 0.35, 0.008]
    size: small
  - id: soap-1
    category: soap
    position: [0.0, 0.35, 0.03]
    rests_on: plate-1
    color: yellow
  - id: razor-1
    category: razor
    position: [0.18, 0.3, 0.01]
    owner: husband
  - id: can-1
    category: can
    position: [0.22, 0.42, 0.08]
    contents: shaving foam
  - id: hairbrush-1
    category: hairbrush
    position: [0.48, 0.3, 0.02]
