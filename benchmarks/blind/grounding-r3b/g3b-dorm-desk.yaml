name: "g3b-dorm-desk"
batch: "grounding-r3b"
description: >
  A student's dorm room desk during exam week: a textbook, highlighters, last
  night's pizza box and an energy drink.
requests:
  - text: "did I leave any Doritos in here?"
    kind: "brand"
    targets: []
    why: "There are no Doritos on the desk."
  - text: "the pink or the yellow highlighter, doesnt matter"
    kind: "alternative"
    targets: ["hlyellow", "hlpink"]
  - text: "anything with caffeine?"
    kind: "property"
    targets: ["monster"]
  - text: "it's boiling in here"
    kind: "need"
    targets: ["fan"]
  - text: "is there any food"
    kind: "category"
    targets: ["ramen", "pizza"]
    why: "Soy sauce is a condiment, not food on its own."
  - text: "food i dont have to cook, im way too lazy rn"
    kind: "combined"
    targets: ["pizza"]
    why: "The instant ramen needs hot water; the leftover pizza can be eaten as it is."
objects:
  - id: "ramen"
    category: "packet"
    brand: "maruchan"
    contents: "instant ramen"
    position: [-0.40, 0.50, 0.02]
  - id: "monster"
    category: "can"
    brand: "monster"
    contents: "energy drink"
    position: [-0.30, 0.30, 0.08]
  - id: "soy"
    category: "bottle"
    contents: "soy sauce"
    position: [-0.40, 0.62, 0.07]
  - id: "laptop"
    category: "laptop"
    state: "open"
    position: [0.00, 0.50, 0.10]
  - id: "textbook"
    category: "textbook"
    kind: "biology"
    position: [0.10, 0.25, 0.03]
  - id: "hlyellow"
    category: "highlighter"
    color: "yellow"
    position: [0.25, 0.20, 0.01]
  - id: "hlpink"
    category: "highlighter"
    color: "pink"
    position: [0.30, 0.22, 0.01]
  - id: "postit"
    category: "sticky notes"
    brand: "post-it"
    position: [0.20, 0.35, 0.01]
  - id: "fan"
    category: "desk fan"
    position: [0.40, 0.55, 0.10]
  - id: "pizza"
    category: "box"
    contents: "leftover pizza"
    position: [-0.15, 0.60, 0.03]
  - id: "chapstick"
    category: "tube"
    brand: "chapstick"
    contents: "lip balm"
    position: [0.35, 0.35, 0.01]
  - id: "headphones"
    category: "headphones"
    position: [-0.25, 0.18, 0.03]
