name: g14b-kitchen-counter
batch: "grounding-r14b"
description: >
  A kitchen counter. There is a can of Coca-Cola and a can of Diet Coke, a
  bottle of San Pellegrino sparkling water, a glass bottle of orange juice, a
  banana, a red apple and a green apple, a chef's knife, a wooden spoon, a roll
  of paper towels, and a mug of hot coffee.
requests:
  - text: "Could you grab me a piece of fruit?"
    kind: category
    targets: [banana-1, apple-1, apple-2]
  - text: "Pass the Pellegrino, please."
    kind: brand
    targets: [bottle-1]
  - text: "I'm in the mood for something bubbly."
    kind: property
    targets: [can-1, can-2, bottle-1]
    why: "Both colas and the sparkling water are carbonated; orange juice is not."
  - text: "Oh no, I just knocked juice all over the floor."
    kind: need
    targets: [paper-towels-1]
  - text: "A soda, but not a diet one."
    kind: negation
    targets: [can-1]
  - text: "I need a caffeine hit, but nothing with sugar in it."
    kind: combined
    targets: [can-2, mug-1]
    why: "Diet Coke is sugar-free and caffeinated; the coffee is not said to be sweetened. Regular Coke has sugar."
  - text: "What can I stir the sauce with?"
    kind: use
    targets: [spoon-1]
  - text: "Quick, I need to jot down this phone number before I forget it."
    kind: need
    targets: []
    why: "There is no pen, pencil or notepad on the counter."
objects:
  - id: can-1
    category: can
    brand: coca-cola
    contents: cola
    position: [-0.45, 0.30, 0.06]
  - id: can-2
    category: can
    brand: diet coke
    contents: cola
    position: [-0.36, 0.32, 0.06]
  - id: bottle-1
    category: bottle
    brand: san pellegrino
    contents: sparkling water
    position: [-0.25, 0.45, 0.12]
  - id: bottle-2
    category: bottle
    material: glass
    contents: orange juice
    position: [-0.12, 0.48, 0.12]
  - id: banana-1
    category: banana
    position: [0.02, 0.22, 0.02]
  - id: apple-1
    category: apple
    color: red
    position: [0.12, 0.25, 0.04]
  - id: apple-2
    category: apple
    color: green
    position: [0.19, 0.27, 0.04]
  - id: knife-1
    category: knife
    kind: chef's knife
    position: [0.30, 0.15, 0.01]
  - id: spoon-1
    category: spoon
    material: wood
    position: [0.38, 0.18, 0.01]
  - id: paper-towels-1
    category: paper towel roll
    position: [0.48, 0.50, 0.14]
  - id: mug-1
    category: mug
    contents: coffee
    state: hot
    position: [0.05, 0.40, 0.05]
