name: r11b-non-native-sewing
batch: "reading-r11b"
style: "non-native"
description: >
  This is my sewing table. Sewing machine stay at the back, covered with one cloth against
  the dust. In front of machine I have a tin for biscuits, but inside is buttons, not
  biscuits, very many buttons. Three spools of thread: black, white, and red one which is
  almost finish. Big scissors for fabric and small scissors only for cut the threads. Also
  pincushion like a tomato, with the pins in it. Measuring tape is yellow, rolled.
requests:
  - text: the small scissors
    targets: [scissors-2]
  - text: a pair of scissors
    targets: [scissors-1, scissors-2]
  - text: the buttons
    targets: [tin-1]
  - text: the red thread
    targets: [spool-3]
  - text: a spool of thread
    targets: [spool-1, spool-2, spool-3]
  - text: bring the sewing machine
    targets: [machine-1]
  - text: the pincushion
    targets: [pincushion-1]
objects:
  - {id: machine-1, category: sewing machine, position: [0.0, 0.55, 0.15]}
  - {id: cloth-1, category: cloth, position: [0.0, 0.55, 0.31], rests_on: machine-1}
  - {id: tin-1, category: tin, position: [0.0, 0.3, 0.04], kind: biscuit tin, contents: buttons}
  - {id: spool-1, category: spool, position: [-0.3, 0.25, 0.025], color: black, contents: thread}
  - {id: spool-2, category: spool, position: [-0.25, 0.25, 0.025], color: white, contents: thread}
  - {id: spool-3, category: spool, position: [-0.2, 0.25, 0.025], color: red, contents: thread, state: almost finished}
  - {id: scissors-1, category: scissors, position: [0.3, 0.15, 0.01], size: 2, use: fabric}
  - {id: scissors-2, category: scissors, position: [0.4, 0.2, 0.01], size: 1, use: threads}
  - {id: pincushion-1, category: pincushion, position: [-0.4, 0.1, 0.03], shape: tomato}
  - {id: tape-1, category: tape measure, position: [0.2, 0.05, 0.01], color: yellow, state: rolled}
