name: g7b-dining-table
batch: "grounding-r7b"
description: >
  A dining table set for dinner: a plate of roast chicken that has gone cold, a
  steaming bowl of mashed potatoes, a gravy boat full of hot gravy and a bowl of
  green salad. There is a glass of red wine, a glass of water and an open bottle
  of Barefoot merlot. A salt shaker and a pepper shaker stand in the middle,
  with a fork, a knife, a white cloth napkin and an unlit candle.
requests:
  - text: "Pass the seasoning, please."
    kind: category
    targets: [shaker-1, shaker-2]
  - text: "Top me up from the Barefoot, would you?"
    kind: brand
    targets: [bottle-1]
  - text: "Is anything on here still warm?"
    kind: property
    targets: [bowl-1, gravy-1]
    why: "The mashed potatoes are steaming and the gravy is hot; the chicken has gone cold."
  - text: "Ugh, I've got gravy all over my fingers."
    kind: need
    targets: [napkin-1]
  - text: "Something to drink, anything but the wine."
    kind: negation
    targets: [glass-2]
  - text: "Something to carve this chicken with."
    kind: use
    targets: [knife-1]
  - text: "The glass I was drinking the red from, hand it back."
    kind: reference
    targets: [glass-1]
  - text: "A cold side dish without any meat in it."
    kind: combined
    targets: [bowl-2]
    why: "The salad is the cold meat-free dish; the chicken is cold but it is meat."
objects:
  - id: plate-1
    category: plate
    contents: roast chicken
    state: cold
    position: [0.00, 0.40, 0.03]
  - id: bowl-1
    category: bowl
    contents: mashed potatoes
    state: hot
    position: [-0.25, 0.45, 0.04]
  - id: gravy-1
    category: gravy boat
    contents: gravy
    state: hot
    position: [0.20, 0.48, 0.04]
  - id: bowl-2
    category: bowl
    contents: green salad
    position: [0.35, 0.40, 0.05]
  - id: glass-1
    category: glass
    contents: red wine
    position: [0.25, 0.20, 0.08]
  - id: glass-2
    category: glass
    contents: water
    position: [0.33, 0.22, 0.07]
  - id: bottle-1
    category: bottle
    brand: barefoot
    contents: red wine
    state: open
    position: [0.45, 0.30, 0.15]
  - id: shaker-1
    category: salt shaker
    position: [-0.05, 0.60, 0.04]
  - id: shaker-2
    category: pepper shaker
    position: [0.05, 0.60, 0.04]
  - id: fork-1
    category: fork
    position: [-0.20, 0.15, 0.01]
  - id: knife-1
    category: knife
    position: [0.15, 0.15, 0.01]
  - id: napkin-1
    category: napkin
    color: white
    material: cloth
    position: [-0.30, 0.15, 0.005]
  - id: candle-1
    category: candle
    state: unlit
    position: [-0.40, 0.60, 0.10]
