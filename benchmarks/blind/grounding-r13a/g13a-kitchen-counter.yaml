name: g13a-kitchen-counter
batch: "grounding-r13a"
description: >
  On the kitchen counter there's a can of Coca-Cola and a can of Diet Coke, a
  glass bottle of San Pellegrino sparkling water, an open carton of orange
  juice, a banana, two green apples, a chef's knife lying on a wooden cutting
  board, a jar of Nutella and a roll of paper towels.
requests:
  - text: "Grab me a soda, would you?"
    kind: category
    targets: [can-1, can-2]
  - text: "Where'd the Nutella go? Slide it over here."
    kind: brand
    targets: [jar-1]
  - text: "Ugh, I just knocked juice all over the floor."
    kind: need
    targets: [roll-1]
    why: "paper towels are the only thing here for mopping up a spill"
  - text: "Some fruit — anything except the banana."
    kind: negation
    targets: [apple-1, apple-2]
  - text: "What can I cut this loaf with?"
    kind: use
    targets: [knife-1]
  - text: "Something fizzy that hasn't got sugar in it."
    kind: combined
    targets: [can-2, bottle-1]
    why: "Diet Coke and sparkling water are both fizzy and sugar-free; regular Coke has sugar"
  - text: "Is there anything here with caffeine?"
    kind: property
    targets: [can-1, can-2]
  - text: "Orange juice or an apple, I'm not fussy."
    kind: alternative
    targets: [carton-1, apple-1, apple-2]
objects:
  - id: can-1
    category: can
    brand: coca-cola
    contents: cola
    position: [-0.45, 0.35, 0.06]
  - id: can-2
    category: can
    brand: diet coke
    contents: cola
    position: [-0.35, 0.38, 0.06]
  - id: bottle-1
    category: bottle
    brand: san pellegrino
    contents: sparkling water
    material: glass
    position: [-0.2, 0.5, 0.12]
  - id: carton-1
    category: carton
    contents: orange juice
    state: open
    position: [0.0, 0.55, 0.12]
  - id: banana-1
    category: banana
    position: [0.12, 0.3, 0.02]
  - id: apple-1
    category: apple
    color: green
    position: [0.24, 0.24, 0.04]
  - id: apple-2
    category: apple
    color: green
    position: [0.3, 0.3, 0.04]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.42, 0.45, 0.01]
  - id: knife-1
    category: knife
    kind: chef's knife
    position: [0.42, 0.45, 0.03]
    rests_on: board-1
  - id: jar-1
    category: jar
    brand: nutella
    contents: chocolate hazelnut spread
    position: [0.55, 0.62, 0.07]
  - id: roll-1
    category: paper towel
    position: [-0.55, 0.65, 0.12]
