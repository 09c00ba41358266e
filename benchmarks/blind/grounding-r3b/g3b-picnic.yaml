name: "g3b-picnic"
batch: "grounding-r3b"
description: >
  A picnic spread out on a wooden table in the park on a sunny afternoon, with
  the basket unpacked.
requests:
  - text: "a sandwich without meat in it"
    kind: "negation"
    targets: ["cheesesandwich"]
  - text: "I think my shoulders are getting burned"
    kind: "need"
    targets: ["sunscreen"]
  - text: "an apple or a few strawberries"
    kind: "alternative"
    targets: ["applered", "applegreen", "strawberries"]
  - text: "something hot"
    kind: "property"
    targets: ["thermos"]
  - text: "a fruit that isn't red"
    kind: "combined"
    targets: ["applegreen"]
    why: "The strawberries and the red apple are both red."
  - text: "did anyone bring a corkscrew?"
    kind: "category"
    targets: []
    why: "There is no corkscrew; the rosé has a screw cap anyway."
objects:
  - id: "basket"
    category: "basket"
    state: "empty"
    position: [-0.40, 0.60, 0.12]
  - id: "lemonade"
    category: "bottle"
    contents: "lemonade"
    position: [-0.20, 0.50, 0.12]
  - id: "rose"
    category: "bottle"
    contents: "rosé wine"
    kind: "screw cap"
    position: [-0.10, 0.55, 0.14]
  - id: "thermos"
    category: "thermos"
    contents: "coffee"
    state: "hot"
    position: [0.00, 0.50, 0.12]
  - id: "hamsandwich"
    category: "sandwich"
    kind: "ham"
    position: [-0.15, 0.25, 0.03]
  - id: "cheesesandwich"
    category: "sandwich"
    kind: "cheese"
    position: [-0.05, 0.22, 0.03]
  - id: "crisps"
    category: "bag"
    brand: "walkers"
    contents: "crisps"
    flavor: "cheese and onion"
    position: [0.10, 0.30, 0.04]
  - id: "applered"
    category: "apple"
    color: "red"
    position: [0.20, 0.20, 0.04]
  - id: "applegreen"
    category: "apple"
    color: "green"
    position: [0.27, 0.22, 0.04]
  - id: "strawberries"
    category: "punnet"
    contents: "strawberries"
    position: [0.35, 0.35, 0.04]
  - id: "sunscreen"
    category: "bottle"
    brand: "nivea"
    contents: "sunscreen"
    position: [0.30, 0.55, 0.08]
  - id: "bugspray"
    category: "can"
    contents: "insect repellent"
    position: [0.40, 0.55, 0.08]
