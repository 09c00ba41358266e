name: r5a-digits-sewing
batch: "reading-r5a"
style: "digits"
description: >
  Sewing table: 4 spools of thread, 2 red, 1 white and 1 black. 1 pair of
  scissors, 1 tin of pins, 3 wooden buttons and a couple of needles stuck in
  the pincushion. Also 1 tape measure and 2 fat quarters of fabric, 1 floral
  and 1 striped.
requests:
  - text: a red spool
    targets: [spool-1, spool-2]
  - text: the white thread
    targets: [spool-3]
  - text: give me a button
    targets: [button-1, button-2, button-3]
  - text: the scissors
    targets: [scissors-1]
  - text: the striped fabric
    targets: [fabric-2]
  - text: I need a needle
    targets: [needle-1, needle-2]
  - text: pins
    targets: [tin-1]
objects:
  - {id: spool-1, category: spool, position: [-0.45, 0.50, 0.03], contents: thread, color: red}
  - {id: spool-2, category: spool, position: [-0.38, 0.50, 0.03], contents: thread, color: red}
  - {id: spool-3, category: spool, position: [-0.31, 0.50, 0.03], contents: thread, color: white}
  - {id: spool-4, category: spool, position: [-0.24, 0.50, 0.03], contents: thread, color: black}
  - {id: scissors-1, category: scissors, position: [0.30, 0.12, 0.005]}
  - {id: tin-1, category: tin, position: [0.05, 0.55, 0.02], contents: pins}
  - {id: button-1, category: button, position: [-0.10, 0.20, 0.003], material: wooden}
  - {id: button-2, category: button, position: [-0.07, 0.22, 0.003], material: wooden}
  - {id: button-3, category: button, position: [-0.04, 0.19, 0.003], material: wooden}
  - {id: pincushion-1, category: pincushion, position: [0.20, 0.45, 0.03]}
  - {id: needle-1, category: needle, position: [0.19, 0.45, 0.05], in: pincushion-1}
  - {id: needle-2, category: needle, position: [0.21, 0.46, 0.05], in: pincushion-1}
  - {id: tape-measure-1, category: tape measure, position: [-0.35, 0.15, 0.01]}
  - {id: fabric-1, category: fabric, position: [0.10, 0.25, 0.002], pattern: floral, kind: fat quarter}
  - {id: fabric-2, category: fabric, position: [0.45, 0.35, 0.002], pattern: striped, kind: fat quarter}
