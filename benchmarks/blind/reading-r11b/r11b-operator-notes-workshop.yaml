name: r11b-operator-notes-workshop
batch: "reading-r11b"
style: "operator-notes"
description: >
  Workbench A. Front row, left to right: claw hammer, yellow tape measure, utility knife
  (blade retracted). Back row, left to right: cordless drill with battery fitted, red toolbox
  (lid closed), tin of wood screws (lid off). Two F-clamps lying on the toolbox lid, one on
  top of the other, the upper one is the smaller. Safety glasses centre bench, lenses up.
requests:
  - text: bring me the toolbox
    targets: [toolbox-1]
  - text: a clamp
    targets: [clamp-1, clamp-2]
  - text: the big clamp
    targets: [clamp-1]
  - text: the screws
    targets: [tin-1]
  - text: something to cut with
    targets: [knife-1]
  - text: pass the tape measure
    targets: [tape-1]
objects:
  - {id: hammer-1, category: hammer, position: [-0.45, 0.12, 0.02], kind: claw hammer}
  - {id: tape-1, category: tape measure, position: [-0.1, 0.12, 0.03], color: yellow}
  - {id: knife-1, category: utility knife, position: [0.3, 0.12, 0.01], state: blade retracted}
  - {id: drill-1, category: drill, position: [-0.45, 0.5, 0.1], kind: cordless}
  - {id: toolbox-1, category: toolbox, position: [0.0, 0.5, 0.1], color: red, state: closed}
  - {id: clamp-1, category: clamp, position: [0.0, 0.5, 0.215], rests_on: toolbox-1, kind: f-clamp, size: 2}
  - {id: clamp-2, category: clamp, position: [0.0, 0.5, 0.245], rests_on: clamp-1, kind: f-clamp, size: 1}
  - {id: tin-1, category: tin, position: [0.4, 0.5, 0.04], contents: wood screws, state: open}
  - {id: glasses-1, category: safety glasses, position: [0.05, 0.3, 0.02]}
