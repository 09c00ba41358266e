name: r6b-terse-list-bathroom
batch: "reading-r6b"
style: "terse-list"
description: >
  green toothbrush, white toothbrush, toothpaste, a razor, soap in a soap dish,
  comb, nail clippers, jar of cotton buds
requests:
  - text: the green toothbrush
    targets: [toothbrush-1]
  - text: a toothbrush
    targets: [toothbrush-1, toothbrush-2]
  - text: grab me the soap
    targets: [soap-1]
  - text: cotton buds please
    targets: [jar-1]
  - text: something to cut my nails with
    targets: [clippers-1]
objects:
  - id: toothbrush-1
    category: toothbrush
    position: [-0.30, 0.20, 0.01]
    color: green
  - id: toothbrush-2
    category: toothbrush
    position: [-0.26, 0.22, 0.01]
    color: white
  - id: toothpaste-1
    category: toothpaste
    position: [-0.15, 0.25, 0.015]
  - id: razor-1
    category: razor
    position: [0.05, 0.15, 0.01]
  - id: dish-1
    category: soap dish
    position: [0.25, 0.30, 0.01]
  - id: soap-1
    category: soap
    position: [0.25, 0.30, 0.03]
    in: dish-1
  - id: comb-1
    category: comb
    position: [0.10, 0.40, 0.005]
  - id: clippers-1
    category: nail clippers
    position: [0.35, 0.12, 0.008]
  - id: jar-1
    category: jar
    position: [-0.05, 0.45, 0.05]
    contents: cotton buds
