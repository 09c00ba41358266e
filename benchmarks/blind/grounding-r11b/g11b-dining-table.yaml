name: g11b-dining-table
batch: "grounding-r11b"
description: >
  A dinner table set with a plate of spaghetti, a bowl of green salad, a glass
  of red wine, a glass of water, a bottle of Heinz ketchup, a salt shaker and a
  pepper shaker, a fork, a knife and a spoon, a white cloth napkin, and a
  wicker basket with two bread rolls in it.
requests:
  - text: "Could you pass me a piece of cutlery?"
    kind: category
    targets: [fork-1, knife-1, spoon-1]
  - text: "I've got sauce all down my chin."
    kind: need
    targets: [napkin-1]
  - text: "Is there anything with alcohol in it?"
    kind: property
    targets: [glass-1]
  - text: "That basket, could you send it down this way?"
    kind: reference
    targets: [basket-1]
  - text: "Salt or pepper, either one."
    kind: alternative
    targets: [shaker-1, shaker-2]
  - text: "What can I twirl this spaghetti with?"
    kind: use
    targets: [fork-1, spoon-1]
    why: "A fork is usual; some people twirl against a spoon, so it is acceptable too."
  - text: "Something to drink, but nothing alcoholic, I'm driving home."
    kind: negation
    targets: [glass-2]
  - text: "Is there any dessert left?"
    kind: category
    targets: []
    why: "Pasta, salad, bread and condiments only; nothing sweet for dessert."
objects:
  - id: plate-1
    category: plate
    contents: spaghetti
    position: [0.00, 0.20, 0.02]
  - id: bowl-1
    category: bowl
    contents: salad
    position: [0.25, 0.40, 0.04]
  - id: glass-1
    category: wine glass
    contents: red wine
    position: [0.22, 0.20, 0.09]
  - id: glass-2
    category: glass
    contents: water
    position: [0.30, 0.22, 0.06]
  - id: bottle-1
    category: bottle
    brand: "heinz"
    contents: ketchup
    position: [-0.30, 0.45, 0.10]
  - id: shaker-1
    category: salt shaker
    position: [-0.15, 0.45, 0.04]
  - id: shaker-2
    category: pepper shaker
    position: [-0.10, 0.45, 0.04]
  - id: fork-1
    category: fork
    position: [-0.18, 0.18, 0.01]
  - id: knife-1
    category: knife
    position: [0.16, 0.15, 0.01]
  - id: spoon-1
    category: spoon
    position: [0.19, 0.13, 0.01]
  - id: napkin-1
    category: napkin
    color: white
    material: cloth
    position: [-0.25, 0.15, 0.01]
  - id: basket-1
    category: basket
    material: wicker
    position: [-0.35, 0.60, 0.05]
  - id: roll-1
    category: bread roll
    position: [-0.37, 0.60, 0.05]
    in: basket-1
  - id: roll-2
    category: bread roll
    position: [-0.33, 0.61, 0.05]
    in: basket-1
