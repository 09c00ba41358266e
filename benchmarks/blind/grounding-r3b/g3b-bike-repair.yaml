name: "g3b-bike-repair"
batch: "grounding-r3b"
description: >
  A workbench next to a bike repair stand in a garage, with tools, spares and
  lubricants spread out around a bike that has a flat rear tyre.
requests:
  - text: "ugh, back tyre's flat again"
    kind: "need"
    targets: ["pump", "patchkit", "innertube", "lever1", "lever2"]
    why: "Fixing a flat can start with the pump, the patch kit, the spare tube or the tyre levers; each is a sensible thing to hand over."
  - text: "the WD-40, where is it"
    kind: "brand"
    targets: ["wd40"]
  - text: "something to tighten this bolt"
    kind: "use"
    targets: ["multitool", "spanner"]
  - text: "the chain's squeaking - the little bottle of oil I used on it last time"
    kind: "reference"
    targets: ["lube"]
  - text: "electrical tape or duct tape?"
    kind: "alternative"
    targets: []
    why: "There is no tape of any kind on the bench."
  - text: "a rag, not the greasy one"
    kind: "negation"
    targets: ["ragclean"]
objects:
  - id: "lever1"
    category: "tire lever"
    color: "blue"
    position: [-0.30, 0.20, 0.01]
  - id: "lever2"
    category: "tire lever"
    color: "blue"
    position: [-0.26, 0.21, 0.01]
  - id: "pump"
    category: "floor pump"
    position: [-0.42, 0.55, 0.30]
  - id: "patchkit"
    category: "tin"
    contents: "puncture patches"
    position: [-0.15, 0.30, 0.02]
  - id: "multitool"
    category: "multi-tool"
    position: [0.00, 0.22, 0.01]
  - id: "lube"
    category: "bottle"
    contents: "chain oil"
    position: [0.15, 0.45, 0.06]
  - id: "wd40"
    category: "can"
    brand: "wd-40"
    contents: "lubricant spray"
    position: [0.25, 0.50, 0.10]
  - id: "raggreasy"
    category: "rag"
    state: "greasy"
    position: [0.30, 0.25, 0.01]
  - id: "ragclean"
    category: "rag"
    state: "clean"
    position: [0.38, 0.30, 0.01]
  - id: "innertube"
    category: "inner tube"
    state: "new"
    position: [-0.05, 0.55, 0.03]
  - id: "spanner"
    category: "spanner"
    position: [0.10, 0.18, 0.01]
  - id: "zipties"
    category: "bag"
    contents: "zip ties"
    position: [0.40, 0.60, 0.02]
