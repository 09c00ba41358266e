name: r9a-typos-office
batch: "reading-r9a"
style: "typos"
description: >
  Desk has a monitr, a wirless mouse, a pair of headphnes hanging off the lamp, and a pile of envolopes
  with a roll of stamps on top. There are two highlighters, a pink one and a grene one. Also my wallett.
requests:
  - text: the green highlighter
    targets: [hl-2]
  - text: a highlighter
    targets: [hl-1, hl-2]
  - text: the headphones
    targets: [headphones-1]
  - text: the stamps
    targets: [stamps-1]
  - text: my wallet
    targets: [wallet-1]
  - text: the mouse
    targets: [mouse-1]
objects:
  - id: monitor-1
    category: monitor
    position: [0.0, 0.55, 0.20]
  - id: mouse-1
    category: mouse
    position: [0.30, 0.15, 0.02]
    kind: wireless
  - id: lamp-1
    category: lamp
    position: [-0.45, 0.50, 0.20]
  - id: headphones-1
    category: headphones
    position: [-0.45, 0.50, 0.30]
    rests_on: lamp-1
  - id: env-1
    category: envelope
    position: [-0.20, 0.20, 0.002]
  - id: env-2
    category: envelope
    position: [-0.20, 0.20, 0.004]
    rests_on: env-1
  - id: env-3
    category: envelope
    position: [-0.20, 0.20, 0.006]
    rests_on: env-2
  - id: stamps-1
    category: roll of stamps
    position: [-0.20, 0.20, 0.02]
    rests_on: env-3
  - id: hl-1
    category: highlighter
    position: [0.15, 0.10, 0.01]
    color: pink
  - id: hl-2
    category: highlighter
    position: [0.20, 0.10, 0.01]
    color: green
  - id: wallet-1
    category: wallet
    position: [0.45, 0.25, 0.01]
