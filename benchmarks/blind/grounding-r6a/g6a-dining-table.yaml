name: g6a-dining-table
batch: "grounding-r6a"
description: >
  A set dining table: a bowl of mashed potatoes, a bowl of green salad, a
  glass of red wine and a glass of water, an open bottle of merlot, salt and
  pepper shakers, a gravy boat full of gravy, a white cloth napkin, a fork, a
  steak knife, a soup spoon and a lit candle.
requests:
  - text: Whatever's in that boat, I want it all over my potatoes.
    kind: reference
    targets: [boat-1]
  - text: Could I get a piece of cutlery? Mine just fell on the floor.
    kind: category
    targets: [fork-1, knife-1, spoon-1]
  - text: Could you pass the salad, or the potatoes?
    kind: alternative
    targets: [bowl-2, bowl-1]
  - text: Anything alcoholic on the table?
    kind: property
    targets: [glass-1, bottle-1]
  - text: I've just got gravy all down my chin.
    kind: need
    targets: [napkin-1]
  - text: Something to drink that isn't alcoholic, please. I'm driving.
    kind: negation
    targets: [glass-2]
  - text: This steak's as tough as old boots. Got anything that'll cut it?
    kind: use
    targets: [knife-1]
  - text: Is there any bread going?
    kind: category
    targets: []
    why: There is no bread on the table.
objects:
  - id: bowl-1
    category: bowl
    contents: mashed potatoes
    position: [-0.2, 0.5, 0.05]
  - id: bowl-2
    category: bowl
    contents: salad
    position: [0.2, 0.5, 0.05]
  - id: glass-1
    category: glass
    contents: red wine
    position: [0.3, 0.25, 0.08]
  - id: glass-2
    category: glass
    contents: water
    position: [0.38, 0.22, 0.07]
  - id: bottle-1
    category: bottle
    contents: wine
    kind: merlot
    state: open
    position: [0.45, 0.4, 0.15]
  - id: shaker-1
    category: salt shaker
    position: [-0.05, 0.4, 0.04]
  - id: shaker-2
    category: pepper shaker
    position: [0.0, 0.4, 0.04]
  - id: boat-1
    category: gravy boat
    contents: gravy
    position: [0.0, 0.6, 0.05]
  - id: napkin-1
    category: napkin
    color: white
    material: cloth
    position: [-0.3, 0.15, 0.005]
  - id: fork-1
    category: fork
    position: [-0.2, 0.15, 0.005]
  - id: knife-1
    category: knife
    kind: steak knife
    position: [0.15, 0.15, 0.005]
  - id: spoon-1
    category: spoon
    kind: soup spoon
    position: [0.2, 0.15, 0.005]
  - id: candle-1
    category: candle
    state: lit
    position: [0.0, 0.75, 0.1]
