name: r13b-terse-list-workshop
batch: "reading-r13b"
style: "terse-list"
description: >
  Claw hammer, tape measure, box of screws, three chisels (small, medium, large),
  safety glasses, a rag, oil can.
requests:
  - text: the biggest chisel
    targets: [chisel-3]
  - text: give me a chisel
    targets: [chisel-1, chisel-2, chisel-3]
  - text: the smallest chisel please
    targets: [chisel-1]
  - text: pass the hammer
    targets: [hammer-1]
  - text: I need the screws
    targets: [box-1]
  - text: something to wipe my hands on
    targets: [rag-1]
objects:
  - id: hammer-1
    category: hammer
    position: [-0.45, 0.30, 0.02]
    kind: claw
  - id: tape-1
    category: tape measure
    position: [-0.25, 0.20, 0.03]
  - id: box-1
    category: box
    position: [-0.10, 0.50, 0.04]
    contents: screws
  - id: chisel-1
    category: chisel
    position: [0.10, 0.20, 0.01]
    size: 1
  - id: chisel-2
    category: chisel
    position: [0.16, 0.20, 0.01]
    size: 2
  - id: chisel-3
    category: chisel
    position: [0.22, 0.20, 0.015]
    size: 3
  - id: glasses-1
    category: safety glasses
    position: [0.40, 0.35, 0.02]
  - id: rag-1
    category: rag
    position: [0.45, 0.15, 0.01]
  - id: can-1
    category: oil can
    position: [0.30, 0.60, 0.06]
