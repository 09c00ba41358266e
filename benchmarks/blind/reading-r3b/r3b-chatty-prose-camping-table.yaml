name: "r3b-chatty-prose-camping-table"
style: "chatty-prose"
batch: "reading-r3b"
description: >
  We finally got the folding table up after Dave spent twenty minutes swearing
  at the legs, honestly it was better than television. So, on it now: on the
  left there's the little gas stove with our dented old pot sitting on top of
  it, full of water for the pasta later. Next to that is the lantern, which is
  on already because it's getting dark so early. Then there are two enamel
  mugs, a blue one and a red speckled one, the red one's mine, and in between
  the mugs there's a box of matches. At the back on the right there's a bag of
  marshmallows we bought for the kids, though I suspect Dave will eat most of
  them, and my penknife next to it. The firewood is still in the car, we'll
  sort that out tomorrow.
requests:
  - text: "pass me the blue mug"
    targets: ["mug-1"]
  - text: "can you bring me the stove? I want to move it off the table"
    targets: ["stove-1"]
  - text: "grab my knife for me"
    targets: ["knife-1"]
  - text: "the marshmallows!"
    targets: ["bag-1"]
  - text: "my mug, the red one"
    targets: ["mug-2"]
objects:
  - id: "stove-1"
    category: "stove"
    position: [-0.4, 0.35, 0.05]
    kind: "gas"
  - id: "pot-1"
    category: "pot"
    position: [-0.4, 0.35, 0.16]
    rests_on: "stove-1"
    contents: "water"
    state: "dented"
  - id: "lantern-1"
    category: "lantern"
    position: [-0.15, 0.35, 0.12]
    state: "on"
  - id: "mug-1"
    category: "mug"
    position: [0.05, 0.3, 0.05]
    color: "blue"
    material: "enamel"
  - id: "box-1"
    category: "box"
    position: [0.15, 0.3, 0.01]
    contents: "matches"
  - id: "mug-2"
    category: "mug"
    position: [0.25, 0.3, 0.05]
    color: "red"
    pattern: "speckled"
    material: "enamel"
  - id: "bag-1"
    category: "bag"
    position: [0.35, 0.6, 0.04]
    contents: "marshmallows"
  - id: "knife-1"
    category: "penknife"
    position: [0.5, 0.6, 0.01]
