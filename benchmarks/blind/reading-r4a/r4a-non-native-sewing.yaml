name: r4a-non-native-sewing
batch: "reading-r4a"
style: "non-native"
description: >
  This is my sewing table. The machine is in middle, it is white colour, and on
  it lie scissors. Left side is pin cushion like a tomato, with many pins in.
  Also there are four spool of thread in front: black, white, and two of them
  yellow, but one yellow is almost finish. A measure tape, the soft one, is roll
  up near to the machine on right. In the front a blue fabric, folded.
requests:
  - text: "the yellow thread"
    targets: [spool-3, spool-4]
  - text: "the thread that's almost finished"
    targets: [spool-4]
  - text: "my scissors"
    targets: [scissors-1]
  - text: "a spool of thread"
    targets: [spool-1, spool-2, spool-3, spool-4]
  - text: "the sewing machine"
    targets: [machine-1]
  - text: "the blue fabric"
    targets: [fabric-1]
objects:
  - id: machine-1
    category: sewing machine
    position: [0.0, 0.5, 0.15]
    color: white
  - id: scissors-1
    category: scissors
    position: [0.0, 0.5, 0.31]
    rests_on: machine-1
  - id: pincushion-1
    category: pin cushion
    position: [-0.4, 0.45, 0.03]
    shape: tomato
  - id: spool-1
    category: spool
    position: [-0.3, 0.2, 0.025]
    color: black
  - id: spool-2
    category: spool
    position: [-0.25, 0.2, 0.025]
    color: white
  - id: spool-3
    category: spool
    position: [-0.2, 0.2, 0.025]
    color: yellow
  - id: spool-4
    category: spool
    position: [-0.15, 0.2, 0.025]
    color: yellow
    state: almost finished
  - id: tape-1
    category: tape measure
    position: [0.28, 0.45, 0.02]
    kind: soft
    state: rolled up
  - id: fabric-1
    category: fabric
    position: [0.1, 0.12, 0.02]
    color: blue
    state: folded
