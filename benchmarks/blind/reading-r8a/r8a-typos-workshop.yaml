name: r8a-typos-workshop
batch: "reading-r8a"
style: "typos"
description: >
  On the workbench: hamer, a box of nials, tape mesure (yelow), 2 chisles - the wider one is
  blunt, a sprit levle, safty goggles, a hand saw and a half-empty bottel of wood glue. The saw is
  right at the bakc, dont knock it off.
requests:
  - text: the narrow chisel
    targets: [chisel-2]
  - text: a chisel
    targets: [chisel-1, chisel-2]
  - text: the blunt chisel
    targets: [chisel-1]
  - text: pass the nails
    targets: [box-1]
  - text: hand me the goggles
    targets: [goggles-1]
  - text: the spirit level
    targets: [level-1]
objects:
  - {id: hammer-1, category: hammer, position: [-0.40, 0.30, 0.02]}
  - {id: box-1, category: box, position: [-0.25, 0.40, 0.03], contents: nails}
  - {id: tape-measure-1, category: tape measure, position: [-0.10, 0.25, 0.03], color: yellow}
  - {id: chisel-1, category: chisel, position: [0.05, 0.20, 0.01], size: 2, state: blunt}
  - {id: chisel-2, category: chisel, position: [0.10, 0.20, 0.01], size: 1}
  - {id: level-1, category: spirit level, position: [0.00, 0.45, 0.02]}
  - {id: goggles-1, category: safety goggles, position: [0.30, 0.25, 0.03]}
  - {id: saw-1, category: saw, position: [0.10, 0.75, 0.01], kind: hand}
  - {id: bottle-1, category: bottle, position: [0.40, 0.45, 0.08], contents: wood glue, state: half-empty}
