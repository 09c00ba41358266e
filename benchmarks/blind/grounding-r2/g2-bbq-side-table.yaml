name: "g2-bbq-side-table"
batch: "grounding-r2"
description: "Side table next to the grill: a plate of raw burger patties, a plate of hot grilled corn, a bottle of Sweet Baby Ray's barbecue sauce, a basting brush, a meat thermometer, a metal spatula, a bag of charcoal, a lighter, an ice-cold can of Bud Light, a room-temperature bottle of blue Gatorade and a closed cooler."
requests:
  - text: "something to check if the burgers are done"
    kind: "use"
    targets: ["mthermo-1"]
  - text: "which of these is still hot?"
    kind: "property"
    targets: ["plate-corn"]
  - text: "something to flip the burgers"
    kind: "use"
    targets: ["spatula-1"]
  - text: "the Sweet Baby Ray's"
    kind: "brand"
    targets: ["sbr-1"]
  - text: "I need to get the coals going"
    kind: "need"
    targets: ["lighter-1"]
  - text: "a cold soda"
    kind: "combined"
    targets: []
    why: "the cold can is beer; the Gatorade is warm and not soda"
objects:
  - id: "plate-raw"
    category: "plate"
    position: [-0.4, 0.3, 0.01]
    contents: "burger patties"
    state: "raw"
  - id: "plate-corn"
    category: "plate"
    position: [-0.18, 0.22, 0.02]
    contents: "corn"
    state: "grilled"
    temperature: "hot"
  - id: "sbr-1"
    category: "bottle"
    position: [-0.1, 0.45, 0.1]
    brand: "sweet baby ray's"
    contents: "barbecue sauce"
  - id: "brush-1"
    category: "basting brush"
    position: [0.03, 0.22, 0.01]
  - id: "mthermo-1"
    category: "thermometer"
    position: [0.14, 0.22, 0.01]
    kind: "meat"
  - id: "spatula-1"
    category: "spatula"
    position: [0.25, 0.22, 0.01]
    material: "metal"
  - id: "charcoal-1"
    category: "bag"
    position: [-0.45, 0.65, 0.15]
    contents: "charcoal"
  - id: "lighter-1"
    category: "lighter"
    position: [0.38, 0.18, 0.01]
  - id: "budlight-1"
    category: "can"
    position: [0.3, 0.5, 0.06]
    brand: "bud light"
    contents: "beer"
    temperature: "cold"
  - id: "gatorade-1"
    category: "bottle"
    position: [0.42, 0.5, 0.11]
    brand: "gatorade"
    color: "blue"
    temperature: "warm"
  - id: "cooler-1"
    category: "cooler"
    position: [0.1, 0.75, 0.2]
    state: "closed"
