name: "g2-workshop-bench-tools"
batch: "grounding-r2"
description: "On the workshop bench you'll find a claw hammer with a wooden handle, two red-handled screwdrivers (a flathead and a Phillips), a yellow DeWalt cordless drill, an adjustable wrench, a tape measure, a pair of pliers, a box cutter and a small glass jar of nails. A greasy rag is crumpled up at the back."
requests:
  - text: "hand me a tool"
    kind: "category"
    targets: ["hammer-1", "sd-flat", "sd-phil", "drill-1", "wrench-1", "tape-1", "pliers-1", "cutter-1"]
    why: "the jar of nails and the rag are not tools"
  - text: "I need something to tighten this bolt"
    kind: "use"
    targets: ["wrench-1"]
    why: "pliers could grip a bolt in a pinch but the wrench is what people mean"
  - text: "a Phillips or a flathead, doesn't matter"
    kind: "alternative"
    targets: ["sd-flat", "sd-phil"]
  - text: "anything battery-powered?"
    kind: "property"
    targets: ["drill-1"]
  - text: "where's the DeWalt? bring it here"
    kind: "brand"
    targets: ["drill-1"]
objects:
  - id: "hammer-1"
    category: "hammer"
    position: [-0.5, 0.3, 0.02]
    kind: "claw"
    handle: "wood"
  - id: "sd-flat"
    category: "screwdriver"
    position: [-0.3, 0.25, 0.015]
    kind: "flathead"
    color: "red"
  - id: "sd-phil"
    category: "screwdriver"
    position: [-0.22, 0.25, 0.015]
    kind: "phillips"
    color: "red"
  - id: "drill-1"
    category: "drill"
    position: [0.0, 0.45, 0.1]
    brand: "dewalt"
    color: "yellow"
    kind: "cordless"
  - id: "wrench-1"
    category: "wrench"
    position: [0.2, 0.25, 0.01]
    kind: "adjustable"
  - id: "tape-1"
    category: "tape measure"
    position: [0.35, 0.25, 0.03]
  - id: "pliers-1"
    category: "pliers"
    position: [0.45, 0.38, 0.01]
  - id: "cutter-1"
    category: "box cutter"
    position: [-0.1, 0.2, 0.01]
  - id: "jar-1"
    category: "jar"
    position: [0.35, 0.58, 0.05]
    material: "glass"
    size: 1
    contents: "nails"
  - id: "rag-1"
    category: "rag"
    position: [-0.3, 0.6, 0.02]
    state: "dirty"
    note: "greasy"
