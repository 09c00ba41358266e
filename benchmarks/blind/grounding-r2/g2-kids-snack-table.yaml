name: "g2-kids-snack-table"
batch: "grounding-r2"
description: "Snack time at the kids' table! Three Capri Sun pouches (orange, cherry and tropical punch), a box of animal crackers, a red apple, a green apple, a peeled clementine, a plastic sippy cup of milk, a tub of blue Play-Doh and a box of Crayola crayons."
requests:
  - text: "a juice that isn't orange"
    kind: "negation"
    targets: ["cs-cherry", "cs-trop"]
  - text: "a red fruit for him, maybe?"
    kind: "combined"
    targets: ["apple-red"]
    why: "the cherry pouch is juice, not fruit"
  - text: "a piece of fruit please"
    kind: "category"
    targets: ["apple-red", "apple-green", "clem-1"]
  - text: "the Crayola ones"
    kind: "brand"
    targets: ["crayons-1"]
  - text: "she's thirsty, give her something"
    kind: "need"
    targets: ["cs-orange", "cs-cherry", "cs-trop", "sippy-1"]
  - text: "anything crunchy for her?"
    kind: "property"
    targets: ["crackers-1", "apple-red", "apple-green"]
    why: "apples count as crunchy; the peeled clementine doesn't"
objects:
  - id: "cs-orange"
    category: "pouch"
    position: [-0.4, 0.25, 0.04]
    brand: "capri sun"
    flavor: "orange"
    contents: "juice"
  - id: "cs-cherry"
    category: "pouch"
    position: [-0.3, 0.25, 0.04]
    brand: "capri sun"
    flavor: "cherry"
    contents: "juice"
  - id: "cs-trop"
    category: "pouch"
    position: [-0.2, 0.25, 0.04]
    brand: "capri sun"
    flavor: "tropical punch"
    contents: "juice"
  - id: "crackers-1"
    category: "box"
    position: [0.0, 0.45, 0.06]
    contents: "animal crackers"
  - id: "apple-red"
    category: "apple"
    position: [0.15, 0.25, 0.04]
    color: "red"
  - id: "apple-green"
    category: "apple"
    position: [0.25, 0.25, 0.04]
    color: "green"
  - id: "clem-1"
    category: "clementine"
    position: [0.35, 0.25, 0.03]
    state: "peeled"
  - id: "sippy-1"
    category: "sippy cup"
    position: [-0.35, 0.5, 0.06]
    material: "plastic"
    contents: "milk"
  - id: "playdoh-1"
    category: "tub"
    position: [0.3, 0.5, 0.04]
    brand: "play-doh"
    color: "blue"
  - id: "crayons-1"
    category: "box"
    position: [0.45, 0.45, 0.03]
    brand: "crayola"
    contents: "crayons"
