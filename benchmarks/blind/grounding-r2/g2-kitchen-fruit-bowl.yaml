name: "g2-kitchen-fruit-bowl"
batch: "grounding-r2"
description: "A big ceramic fruit bowl on the kitchen counter holds two green apples, a red apple and a banana, with an orange perched on top of the apples. Next to the bowl: a lemon, a bunch of purple grapes on a plate, a mango, a paring knife and a jar of Jif peanut butter."
requests:
  - text: "some fruit, but no apples"
    kind: "negation"
    targets: ["banana-1", "orange-1", "lemon-1", "grapes-1", "mango-1"]
    why: "a lemon is a fruit even if few eat it on its own"
  - text: "can I get a green apple?"
    kind: "combined"
    targets: ["apple-g1", "apple-g2"]
  - text: "the one sitting on top of the apples"
    kind: "reference"
    targets: ["orange-1"]
  - text: "I want something really sour"
    kind: "property"
    targets: ["lemon-1"]
    why: "green apples are tart, but the lemon is the sour one"
  - text: "could you pass me a citrus fruit, please?"
    kind: "category"
    targets: ["orange-1", "lemon-1"]
objects:
  - id: "bowl-1"
    category: "bowl"
    position: [-0.15, 0.4, 0.05]
    material: "ceramic"
    size: 2
  - id: "apple-g1"
    category: "apple"
    position: [-0.22, 0.4, 0.08]
    in: "bowl-1"
    color: "green"
  - id: "apple-g2"
    category: "apple"
    position: [-0.08, 0.4, 0.08]
    in: "bowl-1"
    color: "green"
  - id: "apple-r1"
    category: "apple"
    position: [-0.15, 0.48, 0.08]
    in: "bowl-1"
    color: "red"
  - id: "banana-1"
    category: "banana"
    position: [-0.15, 0.31, 0.07]
    in: "bowl-1"
    color: "yellow"
  - id: "orange-1"
    category: "orange"
    position: [-0.15, 0.43, 0.14]
    rests_on: ["apple-g1", "apple-g2", "apple-r1"]
    in: "bowl-1"
  - id: "lemon-1"
    category: "lemon"
    position: [0.1, 0.3, 0.03]
    color: "yellow"
  - id: "plate-1"
    category: "plate"
    position: [0.25, 0.52, 0.01]
  - id: "grapes-1"
    category: "grapes"
    position: [0.25, 0.52, 0.04]
    rests_on: "plate-1"
    color: "purple"
  - id: "mango-1"
    category: "mango"
    position: [0.4, 0.28, 0.05]
  - id: "pknife-1"
    category: "knife"
    position: [0.1, 0.14, 0.01]
    kind: "paring"
  - id: "pb-1"
    category: "jar"
    position: [0.45, 0.58, 0.07]
    brand: "jif"
    contents: "peanut butter"
