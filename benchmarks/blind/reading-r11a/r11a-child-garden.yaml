name: r11a-child-garden
batch: "reading-r11a"
style: "child"
description: >
  This is the table in the garden. Theres a watering can it is green and its really
  heavy cos theres water in it. And a snail shell that I found by the fence!!! Theres a
  flowerpot with no flower yet just dirt. And 3 stones, a white one and a stripy one
  and a big big grey one. Grandads sunhat is on the table to.
requests:
  - text: "the stripy stone"
    targets: [stone-2]
  - text: "a stone"
    targets: [stone-1, stone-2, stone-3]
  - text: "the biggest stone"
    targets: [stone-3]
  - text: "Grandad's hat"
    targets: [hat-1]
  - text: "the snail shell"
    targets: [shell-1]
  - text: "the watering can"
    targets: [can-1]
objects:
  - id: can-1
    category: watering can
    position: [-0.4, 0.55, 0.15]
    color: green
    contents: water
  - id: shell-1
    category: snail shell
    position: [0.05, 0.2, 0.01]
  - id: pot-1
    category: flowerpot
    position: [-0.1, 0.6, 0.06]
    contents: dirt
  - id: stone-1
    category: stone
    position: [0.2, 0.25, 0.015]
    color: white
  - id: stone-2
    category: stone
    position: [0.28, 0.3, 0.015]
    pattern: stripy
  - id: stone-3
    category: stone
    position: [0.38, 0.35, 0.04]
    color: grey
    size: big
  - id: hat-1
    category: sunhat
    position: [0.2, 0.65, 0.04]
    owner: grandad
