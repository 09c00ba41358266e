name: "g3b-car-cleaning"
batch: "grounding-r3b"
description: >
  A car-cleaning kit laid out on a trestle table in the driveway, next to a car
  that has just been washed.
requests:
  - text: "something to dry the windscreen off with"
    kind: "use"
    targets: ["clothblue", "clothgrey", "chamois"]
  - text: "the windex pls"
    kind: "brand"
    targets: ["windex"]
  - text: "a sponge or a brush, either's fine"
    kind: "alternative"
    targets: ["sponge", "brush"]
  - text: "is there anything that smells nice? the car reeks of dog"
    kind: "property"
    targets: ["freshener"]
  - text: "pass me one of the sprays"
    kind: "category"
    targets: ["windex", "armorall"]
  - text: "there's crumbs all over the back seat"
    kind: "need"
    targets: ["vacuum"]
objects:
  - id: "bucket"
    category: "bucket"
    contents: "soapy water"
    position: [-0.40, 0.40, 0.15]
  - id: "sponge"
    category: "sponge"
    color: "yellow"
    position: [-0.25, 0.25, 0.03]
  - id: "clothblue"
    category: "microfiber cloth"
    color: "blue"
    position: [-0.10, 0.20, 0.01]
  - id: "clothgrey"
    category: "microfiber cloth"
    color: "grey"
    position: [-0.02, 0.22, 0.01]
  - id: "chamois"
    category: "chamois"
    position: [0.08, 0.25, 0.01]
  - id: "windex"
    category: "spray bottle"
    brand: "windex"
    contents: "glass cleaner"
    position: [0.20, 0.50, 0.13]
  - id: "armorall"
    category: "spray bottle"
    brand: "armor all"
    contents: "tire shine"
    position: [0.30, 0.52, 0.13]
  - id: "vacuum"
    category: "handheld vacuum"
    position: [0.35, 0.25, 0.08]
  - id: "freshener"
    category: "air freshener"
    brand: "little trees"
    scent: "pine"
    position: [0.10, 0.60, 0.01]
  - id: "wax"
    category: "tin"
    brand: "turtle wax"
    contents: "car wax"
    position: [-0.05, 0.55, 0.03]
  - id: "brush"
    category: "wheel brush"
    position: [-0.20, 0.55, 0.04]
