name: r10a-digits-hardware
batch: "reading-r10a"
style: "digits"
description: >
  Hardware shop counter: 2 hammers, the bigger 1 with a red handle, the smaller with a black
  one. 8 loose screws in a little tray by the till. 1 tape measure. A pair of pliers. A couple
  of rolls of duct tape, both silver. 3 brass padlocks still in their packaging, lined up at
  the back.
requests:
  - text: the bigger hammer
    targets: [hammer-1]
  - text: a hammer
    targets: [hammer-1, hammer-2]
  - text: pass me a screw
    targets: [screw-1, screw-2, screw-3, screw-4, screw-5, screw-6, screw-7, screw-8]
  - text: the pliers
    targets: [pliers-1]
  - text: a padlock
    targets: [padlock-1, padlock-2, padlock-3]
  - text: a roll of duct tape
    targets: [ducttape-1, ducttape-2]
  - text: the tape measure
    targets: [tape-1]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.4, 0.25, 0.02]
    size: 2
    handle: red
  - id: hammer-2
    category: hammer
    position: [-0.4, 0.38, 0.02]
    size: 1
    handle: black
  - id: tray-1
    category: tray
    position: [0.35, 0.2, 0.01]
  - id: screw-1
    category: screw
    position: [0.31, 0.18, 0.015]
    in: tray-1
  - id: screw-2
    category: screw
    position: [0.33, 0.2, 0.015]
    in: tray-1
  - id: screw-3
    category: screw
    position: [0.35, 0.22, 0.015]
    in: tray-1
  - id: screw-4
    category: screw
    position: [0.37, 0.18, 0.015]
    in: tray-1
  - id: screw-5
    category: screw
    position: [0.39, 0.2, 0.015]
    in: tray-1
  - id: screw-6
    category: screw
    position: [0.34, 0.17, 0.015]
    in: tray-1
  - id: screw-7
    category: screw
    position: [0.36, 0.23, 0.015]
    in: tray-1
  - id: screw-8
    category: screw
    position: [0.32, 0.22, 0.015]
    in: tray-1
  - id: tape-1
    category: tape measure
    position: [-0.1, 0.3, 0.03]
  - id: pliers-1
    category: pliers
    position: [0.1, 0.3, 0.01]
  - id: ducttape-1
    category: duct tape
    position: [-0.15, 0.5, 0.03]
    color: silver
  - id: ducttape-2
    category: duct tape
    position: [-0.05, 0.5, 0.03]
    color: silver
  - id: padlock-1
    category: padlock
    position: [-0.15, 0.7, 0.04]
    material: brass
    state: in packaging
  - id: padlock-2
    category: padlock
    position: [0.0, 0.7, 0.04]
    material: brass
    state: in packaging
  - id: padlock-3
    category: padlock
    position: [0.15, 0.7, 0.04]
    material: brass
    state: in packaging
