name: "r3b-stacks-piles-poker"
style: "stacks-piles"
batch: "reading-r3b"
description: >
  Poker table, my spot: two stacks of chips. The left stack has three red
  chips at the bottom and two blue ones on top of them. The right stack is
  four black chips with a single green chip on top. Behind the stacks there's
  a deck of cards, face down, and my glass of whisky.
requests:
  - text: "the green chip"
    targets: ["chip-10"]
  - text: "a blue chip"
    targets: ["chip-4", "chip-5"]
  - text: "the bottom chip of the left stack"
    targets: ["chip-1"]
  - text: "a yellow chip"
    targets: []
  - text: "my whisky"
    targets: ["glass-1"]
objects:
  - id: "chip-1"
    category: "chip"
    position: [-0.1, 0.2, 0.002]
    color: "red"
  - id: "chip-2"
    category: "chip"
    position: [-0.1, 0.2, 0.006]
    rests_on: "chip-1"
    color: "red"
  - id: "chip-3"
    category: "chip"
    position: [-0.1, 0.2, 0.01]
    rests_on: "chip-2"
    color: "red"
  - id: "chip-4"
    category: "chip"
    position: [-0.1, 0.2, 0.014]
    rests_on: "chip-3"
    color: "blue"
  - id: "chip-5"
    category: "chip"
    position: [-0.1, 0.2, 0.018]
    rests_on: "chip-4"
    color: "blue"
  - id: "chip-6"
    category: "chip"
    position: [0.1, 0.2, 0.002]
    color: "black"
  - id: "chip-7"
    category: "chip"
    position: [0.1, 0.2, 0.006]
    rests_on: "chip-6"
    color: "black"
  - id: "chip-8"
    category: "chip"
    position: [0.1, 0.2, 0.01]
    rests_on: "chip-7"
    color: "black"
  - id: "chip-9"
    category: "chip"
    position: [0.1, 0.2, 0.014]
    rests_on: "chip-8"
    color: "black"
  - id: "chip-10"
    category: "chip"
    position: [0.1, 0.2, 0.018]
    rests_on: "chip-9"
    color: "green"
  - id: "deck-1"
    category: "deck"
    position: [-0.05, 0.45, 0.01]
    contents: "cards"
    state: "face down"
  - id: "glass-1"
    category: "glass"
    position: [0.15, 0.45, 0.05]
    contents: "whisky"
