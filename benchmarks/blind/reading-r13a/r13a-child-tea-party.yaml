name: r13a-child-tea-party
batch: "reading-r13a"
style: "child"
description: >
  We are having a tea party on the garden table. My teapot is blue with white
  spots. There are four cups, two pink ones and a yellow one and one that has a
  crack in it. My doll Rosie is sitting in the middle because shes the queen.
  There is a plate with three biscuits and one has a bite out of it because my
  brother did it. And a daisy in a jam jar that I picked.
requests:
  - text: "a pink cup"
    targets: [cup-1, cup-2]
  - text: "the cup with the crack"
    targets: [cup-4]
  - text: "a biscuit that nobody bit"
    targets: [biscuit-1, biscuit-2]
  - text: "give me Rosie"
    targets: [doll-1]
  - text: "the daisy"
    targets: [flower-1]
  - text: "the teapot"
    targets: [teapot-1]
objects:
  - id: teapot-1
    category: teapot
    position: [-0.30, 0.45, 0.08]
    color: blue
    pattern: white spots
  - id: cup-1
    category: cup
    position: [-0.35, 0.20, 0.03]
    color: pink
  - id: cup-2
    category: cup
    position: [-0.10, 0.18, 0.03]
    color: pink
  - id: cup-3
    category: cup
    position: [0.12, 0.18, 0.03]
    color: yellow
  - id: cup-4
    category: cup
    position: [0.35, 0.20, 0.03]
    state: cracked
  - id: doll-1
    category: doll
    position: [0.00, 0.40, 0.10]
    name: rosie
  - id: plate-1
    category: plate
    position: [0.30, 0.45, 0.01]
  - id: biscuit-1
    category: biscuit
    position: [0.27, 0.45, 0.02]
    rests_on: plate-1
  - id: biscuit-2
    category: biscuit
    position: [0.31, 0.47, 0.02]
    rests_on: plate-1
  - id: biscuit-3
    category: biscuit
    position: [0.33, 0.43, 0.02]
    rests_on: plate-1
    state: bitten
  - id: jar-1
    category: jar
    position: [0.00, 0.65, 0.06]
    kind: jam jar
  - id: flower-1
    category: flower
    position: [0.00, 0.65, 0.12]
    in: jar-1
    kind: daisy
