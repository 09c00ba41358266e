name: r6a-non-native-bathroom
batch: "reading-r6a"
style: "non-native"
description: >
  At the bathroom the shelf under mirror have many things. Electric toothbrush is charging on
  right side. Next to it is perfume of my wife, small bottle from glass, and my aftershave which
  is more big. On left side are the cotton pads in round box and the hair dryer, black colour. In
  front there is one soap in a dish and two hair ties, one pink and other is black.
requests:
  - text: "my wife's perfume"
    targets: [bottle-1]
  - text: "the bigger bottle"
    targets: [bottle-2]
  - text: "a bottle"
    targets: [bottle-1, bottle-2]
  - text: "a hair tie"
    targets: [tie-1, tie-2]
  - text: "something black"
    targets: [dryer-1, tie-2]
  - text: "the soap"
    targets: [soap-1]
  - text: "the toothbrush"
    targets: [toothbrush-1]
objects:
  - id: toothbrush-1
    category: toothbrush
    position: [0.4, 0.4, 0.1]
    kind: electric
    state: charging
  - id: bottle-1
    category: bottle
    position: [0.27, 0.4, 0.05]
    contents: perfume
    owner: wife
    material: glass
    size: 1
  - id: bottle-2
    category: bottle
    position: [0.16, 0.4, 0.08]
    contents: aftershave
    size: 2
  - id: box-1
    category: box
    position: [-0.35, 0.4, 0.04]
    shape: round
    contents: cotton pads
  - id: dryer-1
    category: hair dryer
    position: [-0.17, 0.4, 0.06]
    color: black
  - id: dish-1
    category: dish
    position: [0.0, 0.15, 0.01]
  - id: soap-1
    category: soap
    position: [0.0, 0.15, 0.025]
    in: dish-1
  - id: tie-1
    category: hair tie
    position: [0.2, 0.12, 0.005]
    color: pink
  - id: tie-2
    category: hair tie
    position: [0.25, 0.12, 0.005]
    color: black
