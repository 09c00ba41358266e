name: "g3b-hotel-minibar"
batch: "grounding-r3b"
description: >
  The contents of a hotel room minibar have been emptied out onto the desk,
  next to an empty glass and a bottle opener.
requests:
  - text: "got any booze in there?"
    kind: "category"
    targets: ["beer", "wine"]
  - text: "chuck me the Toblerone, would you"
    kind: "brand"
    targets: ["toblerone"]
  - text: "I'm starving and dinner isn't for another two hours"
    kind: "need"
    targets: ["pringles", "cashews", "toblerone"]
  - text: "a snack, but not the chocolate"
    kind: "negation"
    targets: ["pringles", "cashews"]
  - text: "is there something I can get this cap off with?"
    kind: "use"
    targets: ["opener"]
  - text: "a fizzy drink with no alcohol in it, please"
    kind: "combined"
    targets: ["cola"]
    why: "The Evian is still water and the beer is alcoholic; only the cola is both fizzy and alcohol-free."
objects:
  - id: "cola"
    category: "can"
    brand: "coca-cola"
    contents: "cola"
    position: [-0.30, 0.35, 0.06]
  - id: "beer"
    category: "bottle"
    brand: "heineken"
    contents: "beer"
    position: [-0.18, 0.40, 0.11]
  - id: "water"
    category: "bottle"
    brand: "evian"
    contents: "water"
    position: [-0.05, 0.42, 0.10]
  - id: "wine"
    category: "bottle"
    contents: "red wine"
    kind: "miniature"
    position: [0.08, 0.45, 0.09]
  - id: "pringles"
    category: "can"
    brand: "pringles"
    contents: "crisps"
    flavor: "sour cream and onion"
    position: [0.20, 0.38, 0.07]
  - id: "toblerone"
    category: "bar"
    brand: "toblerone"
    position: [0.30, 0.25, 0.02]
  - id: "cashews"
    category: "bag"
    contents: "salted cashews"
    position: [0.12, 0.22, 0.03]
  - id: "opener"
    category: "bottle opener"
    position: [-0.10, 0.20, 0.01]
  - id: "glass"
    category: "glass"
    state: "empty"
    position: [-0.28, 0.18, 0.05]
