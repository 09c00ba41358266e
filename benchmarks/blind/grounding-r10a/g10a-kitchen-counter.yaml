name: g10a-kitchen-counter
batch: "grounding-r10a"
description: >
  On the kitchen counter there is a can of Coke, a can of Diet Pepsi, a carton
  of orange juice, a green apple, two bananas, a bread knife, and a wooden
  cutting board with a loaf of sourdough on it. A roll of paper towels stands
  at the back.
requests:
  - text: Could you grab me a soft drink?
    kind: category
    targets: [can-1, can-2]
  - text: Hand me the Coke, would you?
    kind: brand
    targets: [can-1]
  - text: I skipped lunch and I'm starving.
    kind: need
    targets: [apple-1, banana-1, banana-2, bread-1]
    why: anything edible that needs no cooking fits; the drinks do not really answer hunger
  - text: Some fruit, anything but a banana.
    kind: negation
    targets: [apple-1]
  - text: What can I slice this loaf with?
    kind: use
    targets: [knife-1]
  - text: Is there anything to drink with no sugar in it?
    kind: property
    targets: [can-2]
    why: Diet Pepsi is sugar-free; the Coke and the orange juice both have sugar
  - text: The fizzy one, but not the diet.
    kind: combined
    targets: [can-1]
  - text: Juice or a Pepsi, whichever you reach first.
    kind: alternative
    targets: [carton-1, can-2]
objects:
  - id: can-1
    category: can
    brand: coca-cola
    contents: cola
    position: [-0.45, 0.30, 0.06]
  - id: can-2
    category: can
    brand: pepsi
    kind: diet
    contents: cola
    position: [-0.35, 0.33, 0.06]
  - id: carton-1
    category: carton
    contents: orange juice
    position: [-0.22, 0.42, 0.12]
  - id: apple-1
    category: apple
    color: green
    position: [0.00, 0.20, 0.04]
  - id: banana-1
    category: banana
    position: [0.10, 0.22, 0.02]
  - id: banana-2
    category: banana
    position: [0.14, 0.26, 0.02]
  - id: knife-1
    category: knife
    kind: bread knife
    position: [0.24, 0.14, 0.01]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.36, 0.34, 0.01]
  - id: bread-1
    category: bread
    kind: sourdough
    shape: loaf
    rests_on: board-1
    position: [0.36, 0.34, 0.07]
  - id: towel-1
    category: paper towel
    shape: roll
    position: [0.50, 0.62, 0.14]
