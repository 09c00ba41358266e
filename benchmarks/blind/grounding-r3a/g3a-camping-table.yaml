name: "g3a-camping-table"
batch: "grounding-r3a"
description: >
  A folding table at a campsite with a lantern, a flashlight, a box of matches,
  a Bic lighter, a bag of Jet-Puffed marshmallows, a box of graham crackers, a
  Hershey's chocolate bar, a cooking pot, a camp stove, a Swiss Army pocket
  knife, a canteen of water and a can of bug spray.
requests:
  - text: "I need something to cut this rope with"
    kind: "use"
    targets: ["knife-1"]
  - text: "man, it's pitch black out here"
    kind: "need"
    targets: ["lantern-1", "flashlight-1"]
  - text: "the hershey's for the s'mores"
    kind: "brand"
    targets: ["hershey-1"]
  - text: "something sweet but not the chocolate"
    kind: "combined"
    targets: ["marshmallows-1", "grahams-1"]
  - text: "the matches or the Bic, either one's fine"
    kind: "alternative"
    targets: ["matches-1", "lighter-1"]
  - text: "did anybody bring the sunscreen?"
    kind: "category"
    targets: []
    why: "there is bug spray but no sunscreen"
objects:
  - id: "lantern-1"
    category: "lantern"
    position: [-0.5, 0.55, 0.12]
  - id: "flashlight-1"
    category: "flashlight"
    position: [-0.35, 0.2, 0.02]
  - id: "matches-1"
    category: "box of matches"
    position: [-0.2, 0.15, 0.01]
  - id: "lighter-1"
    category: "lighter"
    brand: "bic"
    position: [-0.12, 0.18, 0.01]
  - id: "marshmallows-1"
    category: "bag"
    brand: "jet-puffed"
    contents: "marshmallows"
    position: [0.05, 0.4, 0.05]
  - id: "grahams-1"
    category: "box"
    contents: "graham crackers"
    position: [0.15, 0.45, 0.04]
  - id: "hershey-1"
    category: "chocolate bar"
    brand: "hershey's"
    rests_on: "grahams-1"
    position: [0.15, 0.45, 0.085]
  - id: "pot-1"
    category: "pot"
    position: [0.45, 0.5, 0.08]
  - id: "stove-1"
    category: "camp stove"
    position: [0.45, 0.25, 0.06]
  - id: "knife-1"
    category: "pocket knife"
    brand: "swiss army"
    position: [0.25, 0.15, 0.01]
  - id: "canteen-1"
    category: "canteen"
    contents: "water"
    position: [-0.3, 0.45, 0.1]
  - id: "bugspray-1"
    category: "can"
    contents: "bug spray"
    position: [0.0, 0.6, 0.08]
