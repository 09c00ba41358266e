name: "g2-kitchen-cleaning-sink"
batch: "grounding-r2"
description: "By the kitchen sink there's a blue bottle of Dawn dish soap, a yellow sponge, a green scouring pad, a blue spray bottle of Windex, a can of Lysol disinfectant spray, pink rubber gloves, two dish towels (one damp, one dry), a dirty frying pan and a clean glass."
requests:
  - text: "something to dry the dishes with"
    kind: "use"
    targets: ["towel-dry"]
    why: "the damp towel would just smear them"
  - text: "that pan's filthy, hand it here and I'll scrub it"
    kind: "reference"
    targets: ["pan-1"]
  - text: "the Windex please"
    kind: "brand"
    targets: ["windex-1"]
  - text: "a blue bottle"
    kind: "combined"
    targets: ["dawn-1", "windex-1"]
  - text: "a cleaning product that's not a spray"
    kind: "negation"
    targets: ["dawn-1"]
    why: "the sponge and pad are tools rather than products"
objects:
  - id: "dawn-1"
    category: "bottle"
    position: [-0.45, 0.3, 0.1]
    brand: "dawn"
    contents: "dish soap"
    color: "blue"
  - id: "sponge-1"
    category: "sponge"
    position: [-0.3, 0.22, 0.02]
    color: "yellow"
  - id: "pad-1"
    category: "scouring pad"
    position: [-0.2, 0.22, 0.01]
    color: "green"
  - id: "windex-1"
    category: "spray bottle"
    position: [-0.05, 0.42, 0.12]
    brand: "windex"
    contents: "glass cleaner"
    color: "blue"
  - id: "lysol-1"
    category: "can"
    position: [0.1, 0.42, 0.1]
    brand: "lysol"
    contents: "disinfectant spray"
  - id: "gloves-1"
    category: "gloves"
    position: [0.0, 0.18, 0.01]
    color: "pink"
    material: "rubber"
  - id: "towel-damp"
    category: "towel"
    position: [0.22, 0.18, 0.01]
    state: "damp"
    kind: "dish"
  - id: "towel-dry"
    category: "towel"
    position: [0.38, 0.18, 0.01]
    state: "dry"
    kind: "dish"
  - id: "pan-1"
    category: "frying pan"
    position: [0.32, 0.5, 0.03]
    state: "dirty"
  - id: "glass-1"
    category: "glass"
    position: [-0.3, 0.55, 0.07]
    state: "clean"
