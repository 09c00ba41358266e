name: "g3b-home-office-late"
batch: "grounding-r3b"
description: >
  A home office desk at eleven at night after a long day of calls: a cold
  half-drunk coffee, an empty energy drink can and the usual clutter around the
  laptop.
requests:
  - text: "my head is absolutely pounding"
    kind: "need"
    targets: ["advil"]
  - text: "my eyes are sooo dry from staring at this screen all day"
    kind: "need"
    targets: ["visine"]
  - text: "that Red Bull can's empty, bin it for me would you"
    kind: "reference"
    targets: ["redbull"]
  - text: "i need something with caffeine, anything"
    kind: "property"
    targets: ["coffee"]
    why: "The Red Bull can is empty; the cold coffee still has caffeine in it."
  - text: "a drink, just not that cold coffee"
    kind: "negation"
    targets: ["water"]
  - text: "do I have a snack bar anywhere?"
    kind: "category"
    targets: ["granola"]
objects:
  - id: "coffee"
    category: "mug"
    contents: "coffee"
    state: "cold"
    position: [-0.30, 0.30, 0.05]
  - id: "water"
    category: "glass"
    contents: "water"
    position: [-0.38, 0.40, 0.06]
  - id: "laptop"
    category: "laptop"
    state: "open"
    position: [0.00, 0.45, 0.10]
  - id: "phone"
    category: "phone"
    position: [0.30, 0.25, 0.01]
  - id: "charger"
    category: "charging cable"
    position: [0.35, 0.35, 0.01]
  - id: "advil"
    category: "bottle"
    brand: "advil"
    contents: "ibuprofen tablets"
    position: [0.25, 0.55, 0.05]
  - id: "gum"
    category: "pack"
    brand: "extra"
    contents: "chewing gum"
    flavor: "spearmint"
    position: [0.15, 0.20, 0.01]
  - id: "lamp"
    category: "desk lamp"
    state: "off"
    position: [-0.35, 0.60, 0.20]
  - id: "pen"
    category: "pen"
    color: "blue"
    kind: "ballpoint"
    position: [-0.05, 0.18, 0.01]
  - id: "granola"
    category: "bar"
    brand: "nature valley"
    contents: "granola"
    position: [0.20, 0.40, 0.01]
  - id: "redbull"
    category: "can"
    brand: "red bull"
    state: "empty"
    position: [-0.20, 0.50, 0.06]
  - id: "visine"
    category: "bottle"
    brand: "visine"
    contents: "eye drops"
    position: [0.32, 0.50, 0.03]
