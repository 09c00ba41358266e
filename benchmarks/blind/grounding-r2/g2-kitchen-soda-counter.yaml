name: "g2-kitchen-soda-counter"
batch: "grounding-r2"
description: "A kitchen counter after the shopping got unpacked. On the left are three cold cans: a red Coca-Cola, a blue Pepsi and an orange Fanta. Next to them stands a plastic bottle of water, and a white mug of hot coffee sits in front of a silver electric kettle. Further right there's a yellow banana, a red apple, and a chef's knife lying on a wooden cutting board."
requests:
  - text: "Could you grab me a soft drink?"
    kind: "category"
    targets: ["coke-1", "pepsi-1", "fanta-1"]
    why: "water and coffee are not usually called soft drinks"
  - text: "the Pepsi, please"
    kind: "brand"
    targets: ["pepsi-1"]
  - text: "anything with caffeine in it?"
    kind: "property"
    targets: ["coke-1", "pepsi-1", "mug-1"]
    why: "orange Fanta is caffeine-free"
  - text: "I'd like a drink that doesn't come in a can"
    kind: "negation"
    targets: ["water-1", "mug-1"]
  - text: "hand me something to cut the apple with"
    kind: "use"
    targets: ["knife-1"]
  - text: "the can right next to the water bottle"
    kind: "reference"
    targets: ["fanta-1"]
objects:
  - id: "coke-1"
    category: "can"
    position: [-0.45, 0.3, 0.06]
    brand: "coca-cola"
    contents: "cola"
    color: "red"
    temperature: "cold"
  - id: "pepsi-1"
    category: "can"
    position: [-0.33, 0.3, 0.06]
    brand: "pepsi"
    contents: "cola"
    color: "blue"
    temperature: "cold"
  - id: "fanta-1"
    category: "can"
    position: [-0.21, 0.3, 0.06]
    brand: "fanta"
    flavor: "orange"
    color: "orange"
    temperature: "cold"
  - id: "water-1"
    category: "bottle"
    position: [-0.07, 0.32, 0.12]
    contents: "water"
    material: "plastic"
  - id: "mug-1"
    category: "mug"
    position: [0.1, 0.45, 0.05]
    contents: "coffee"
    color: "white"
    temperature: "hot"
  - id: "kettle-1"
    category: "kettle"
    position: [0.12, 0.62, 0.12]
    color: "silver"
    kind: "electric"
  - id: "banana-1"
    category: "banana"
    position: [0.25, 0.18, 0.02]
    color: "yellow"
  - id: "apple-1"
    category: "apple"
    position: [0.4, 0.2, 0.04]
    color: "red"
  - id: "board-1"
    category: "cutting board"
    position: [0.32, 0.42, 0.01]
    material: "wood"
  - id: "knife-1"
    category: "knife"
    position: [0.32, 0.42, 0.025]
    rests_on: "board-1"
    kind: "chef's"
