name: g5b-breakfast-table
batch: "grounding-r5b"
description: >
  A breakfast table with a white mug of hot coffee, a glass of orange juice,
  a box of Cheerios, a carton of milk, a wooden bowl holding a banana and two
  red apples, a jar of Nutella, a butter knife, a plate with a slice of
  buttered toast on it, and a bottle of Tabasco sauce.
requests:
  - text: "Could you grab me a piece of fruit?"
    kind: category
    targets: [banana-1, apple-1, apple-2]
  - text: "Pass the Nutella when you get a sec."
    kind: brand
    targets: [jar-1]
  - text: "Which one of these has caffeine in it? I'll take that."
    kind: property
    targets: [mug-1]
    why: "Only the coffee has caffeine."
  - text: "Ugh, I'm not awake yet."
    kind: need
    targets: [mug-1]
    why: "The hot coffee is the thing that wakes you up."
  - text: "I just buttered that, can you slide it over to me?"
    kind: reference
    targets: [toast-1]
  - text: "Juice or milk, whichever's closer."
    kind: alternative
    targets: [glass-1, carton-1]
  - text: "Something to spread with?"
    kind: use
    targets: [knife-1]
  - text: "One of the red ones from the bowl."
    kind: combined
    targets: [apple-1, apple-2]
objects:
  - id: mug-1
    category: mug
    contents: coffee
    color: white
    state: hot
    position: [0.25, 0.20, 0.05]
  - id: glass-1
    category: glass
    contents: orange juice
    position: [0.38, 0.28, 0.07]
  - id: box-1
    category: box
    contents: cereal
    brand: cheerios
    position: [-0.35, 0.50, 0.15]
  - id: carton-1
    category: carton
    contents: milk
    position: [-0.15, 0.50, 0.12]
  - id: bowl-1
    category: bowl
    material: wood
    position: [0.00, 0.45, 0.04]
  - id: banana-1
    category: banana
    position: [0.00, 0.45, 0.06]
    in: bowl-1
  - id: apple-1
    category: apple
    color: red
    position: [-0.04, 0.43, 0.07]
    in: bowl-1
  - id: apple-2
    category: apple
    color: red
    position: [0.04, 0.47, 0.07]
    in: bowl-1
  - id: jar-1
    category: jar
    contents: chocolate spread
    brand: nutella
    position: [0.15, 0.35, 0.06]
  - id: knife-1
    category: butter knife
    position: [0.05, 0.15, 0.01]
  - id: plate-1
    category: plate
    position: [-0.10, 0.20, 0.01]
  - id: toast-1
    category: toast
    state: buttered
    position: [-0.10, 0.20, 0.025]
    rests_on: plate-1
  - id: bottle-1
    category: bottle
    contents: hot sauce
    brand: tabasco
    position: [0.30, 0.55, 0.07]
