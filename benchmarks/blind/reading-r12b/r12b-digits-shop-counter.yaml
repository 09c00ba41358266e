name: r12b-digits-shop-counter
batch: "reading-r12b"
style: "digits"
description: >
  Shop counter. Till on the left with the card reader next to it. 3 rolls of
  receipt paper beside the till. In the middle, a tray of 12 eggs, a dozen, all
  brown. 2 loaves of bread on the right, 1 sliced and 1 whole. A couple of
  newspapers, folded, at the front edge.
requests:
  - text: an egg
    targets: [egg-01, egg-02, egg-03, egg-04, egg-05, egg-06, egg-07, egg-08, egg-09, egg-10, egg-11, egg-12]
  - text: the sliced loaf
    targets: [loaf-1]
  - text: can you hand me a roll of receipt paper
    targets: [roll-1, roll-2, roll-3]
  - text: a newspaper
    targets: [paper-1, paper-2]
  - text: pass me the card reader
    targets: [reader-1]
objects:
  - id: till-1
    category: till
    position: [-0.5, 0.45, 0.1]
  - id: reader-1
    category: card reader
    position: [-0.3, 0.35, 0.02]
  - id: roll-1
    category: roll
    position: [-0.5, 0.2, 0.03]
    kind: receipt paper
  - id: roll-2
    category: roll
    position: [-0.44, 0.2, 0.03]
    kind: receipt paper
  - id: roll-3
    category: roll
    position: [-0.38, 0.2, 0.03]
    kind: receipt paper
  - id: tray-1
    category: tray
    position: [0.0, 0.4, 0.02]
  - id: egg-01
    category: egg
    position: [-0.1, 0.38, 0.035]
    in: tray-1
    color: brown
  - id: egg-02
    category: egg
    position: [-0.06, 0.38, 0.035]
    in: tray-1
    color: brown
  - id: egg-03
    category: egg
    position: [-0.02, 0.38, 0.035]
    in: tray-1
    color: brown
  - id: egg-04
    category: egg
    position: [0.02, 0.38, 0.035]
    in: tray-1
    color: brown
  - id: egg-05
    category: egg
    position: [0.06, 0.38, 0.035]
    in: tray-1
    color: brown
  - id: egg-06
    category: egg
    position: [0.1, 0.38, 0.035]
    in: tray-1
    color: brown
  - id: egg-07
    category: egg
    position: [-0.1, 0.42, 0.035]
    in: tray-1
    color: brown
  - id: egg-08
    category: egg
    position: [-0.06, 0.42, 0.035]
    in: tray-1
    color: brown
  - id: egg-09
    category: egg
    position: [-0.02, 0.42, 0.035]
    in: tray-1
    color: brown
  - id: egg-10
    category: egg
    position: [0.02, 0.42, 0.035]
    in: tray-1
    color: brown
  - id: egg-11
    category: egg
    position: [0.06, 0.42, 0.035]
    in: tray-1
    color: brown
  - id: egg-12
    category: egg
    position: [0.1, 0.42, 0.035]
    in: tray-1
    color: brown
  - id: loaf-1
    category: loaf
    position: [0.35, 0.45, 0.06]
    state: sliced
  - id: loaf-2
    category: loaf
    position: [0.5, 0.45, 0.06]
    state: whole
  - id: paper-1
    category: newspaper
    position: [-0.1, 0.08, 0.005]
    state: folded
  - id: paper-2
    category: newspaper
    position: [0.15, 0.08, 0.005]
    state: folded
