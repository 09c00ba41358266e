name: r9a-digits-kitchen
batch: "reading-r9a"
style: "digits"
description: >
  Shopping just unpacked onto the counter: a dozen eggs in their carton, 2 cartons of milk (1 whole,
  1 skimmed), 3 tins of tomatoes stacked up, a pair of avocados and 1 loaf of bread at the very back.
requests:
  - text: the skimmed milk
    targets: [milk-2]
  - text: a carton of milk
    targets: [milk-1, milk-2]
  - text: the top tin
    targets: [tin-3]
  - text: an avocado
    targets: [avocado-1, avocado-2]
  - text: the bread
    targets: [loaf-1]
  - text: the egg carton
    targets: [carton-1]
objects:
  - id: carton-1
    category: egg carton
    position: [-0.35, 0.20, 0.04]
    contents: 12 eggs
  - id: milk-1
    category: carton
    position: [-0.10, 0.30, 0.10]
    contents: milk
    kind: whole
  - id: milk-2
    category: carton
    position: [0.0, 0.30, 0.10]
    contents: milk
    kind: skimmed
  - id: tin-1
    category: tin
    position: [0.20, 0.25, 0.05]
    contents: tomatoes
  - id: tin-2
    category: tin
    position: [0.20, 0.25, 0.15]
    rests_on: tin-1
    contents: tomatoes
  - id: tin-3
    category: tin
    position: [0.20, 0.25, 0.25]
    rests_on: tin-2
    contents: tomatoes
  - id: avocado-1
    category: avocado
    position: [0.40, 0.15, 0.04]
  - id: avocado-2
    category: avocado
    position: [0.46, 0.15, 0.04]
  - id: loaf-1
    category: loaf of bread
    position: [0.0, 0.65, 0.06]
