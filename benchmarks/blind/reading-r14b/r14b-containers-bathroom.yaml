name: r14b-containers-bathroom
batch: "reading-r14b"
style: "containers"
description: >-
  Bathroom counter: a toothbrush holder with two toothbrushes in it, a green one
  and a white one. A wicker basket holding a roll of toilet paper and a small
  bottle of lotion. Soap dish with a bar of soap in it. My makeup bag, zipped
  shut, with a lipstick and a mascara inside. A glass of water, and a jar of
  cotton balls, about half full.
requests:
  - text: the green toothbrush
    targets: [toothbrush-1]
  - text: the lipstick
    targets: [lipstick-1]
  - text: the lotion
    targets: [bottle-1]
  - text: toilet paper
    targets: [toilet-paper-1]
  - text: a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: the soap
    targets: [soap-1]
objects:
  - id: holder-1
    category: toothbrush holder
    position: [-0.40, 0.45, 0.05]
  - id: toothbrush-1
    category: toothbrush
    position: [-0.41, 0.45, 0.10]
    in: holder-1
    color: green
  - id: toothbrush-2
    category: toothbrush
    position: [-0.39, 0.45, 0.10]
    in: holder-1
    color: white
  - id: basket-1
    category: basket
    position: [0.35, 0.50, 0.07]
    material: wicker
  - id: toilet-paper-1
    category: toilet paper
    position: [0.32, 0.50, 0.06]
    in: basket-1
  - id: bottle-1
    category: bottle
    position: [0.40, 0.50, 0.05]
    in: basket-1
    contents: lotion
    size: small
  - id: soap-dish-1
    category: soap dish
    position: [-0.20, 0.35, 0.01]
  - id: soap-1
    category: soap
    position: [-0.20, 0.35, 0.025]
    in: soap-dish-1
  - id: bag-1
    category: makeup bag
    position: [0.05, 0.30, 0.05]
    state: zipped
  - id: lipstick-1
    category: lipstick
    position: [0.03, 0.30, 0.04]
    in: bag-1
  - id: mascara-1
    category: mascara
    position: [0.07, 0.30, 0.04]
    in: bag-1
  - id: glass-1
    category: glass
    position: [0.15, 0.20, 0.06]
    contents: water
  - id: jar-1
    category: jar
    position: [-0.05, 0.55, 0.06]
    contents: cotton balls
    state: half full
