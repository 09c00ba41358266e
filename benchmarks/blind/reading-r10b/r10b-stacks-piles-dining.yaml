name: r10b-stacks-piles-dining
batch: "reading-r10b"
style: "stacks-piles"
description: >
  I've cleared the dining table into little stacks so I can wipe it down. On
  the left there's a stack of plates: from the bottom up, two big white
  dinner plates, then a blue side plate, and a small green saucer on the very
  top. Next to that is a tower of three cream bowls, and the top one has a
  crack in it. On the right, three folded napkins in a pile, red, red and a
  yellow one on top. In front of the napkins there's one cup still sitting on
  its own saucer.
requests:
  - text: a white plate
    targets: [plate-1, plate-2]
  - text: the blue plate
    targets: [plate-3]
  - text: the thing on top of the plate stack
    targets: [saucer-1]
  - text: the cracked bowl
    targets: [bowl-3]
  - text: the bowl at the bottom
    targets: [bowl-1]
  - text: a red napkin
    targets: [napkin-1, napkin-2]
  - text: pass me a saucer
    targets: [saucer-1, saucer-2]
objects:
  - id: plate-1
    category: plate
    position: [-0.4, 0.45, 0.01]
    color: white
    size: 3
    kind: dinner plate
  - id: plate-2
    category: plate
    position: [-0.4, 0.45, 0.03]
    rests_on: plate-1
    color: white
    size: 3
    kind: dinner plate
  - id: plate-3
    category: plate
    position: [-0.4, 0.45, 0.05]
    rests_on: plate-2
    color: blue
    kind: side plate
    size: 2
  - id: saucer-1
    category: saucer
    position: [-0.4, 0.45, 0.065]
    rests_on: plate-3
    color: green
    size: 1
  - id: bowl-1
    category: bowl
    position: [-0.1, 0.45, 0.03]
    color: cream
  - id: bowl-2
    category: bowl
    position: [-0.1, 0.45, 0.06]
    rests_on: bowl-1
    color: cream
  - id: bowl-3
    category: bowl
    position: [-0.1, 0.45, 0.09]
    rests_on: bowl-2
    color: cream
    state: cracked
  - id: napkin-1
    category: napkin
    position: [0.35, 0.55, 0.005]
    color: red
    state: folded
  - id: napkin-2
    category: napkin
    position: [0.35, 0.55, 0.015]
    rests_on: napkin-1
    color: red
    state: folded
  - id: napkin-3
    category: napkin
    position: [0.35, 0.55, 0.025]
    rests_on: napkin-2
    color: yellow
    state: folded
  - id: saucer-2
    category: saucer
    position: [0.35, 0.25, 0.008]
  - id: cup-1
    category: cup
    position: [0.35, 0.25, 0.05]
    rests_on: saucer-2
