name: g7b-breakfast-table
batch: "grounding-r7b"
description: >
  A breakfast table. There's a bowl of Cheerios, a carton of milk and a carton
  of Tropicana orange juice, both straight from the fridge. A blue mug of coffee
  and a white mug of green tea sit side by side. There is a plate with a slice of
  buttered toast on it, a butter dish, a jar of Smucker's strawberry jam, a bowl
  of sugar, a spoon and a butter knife.
requests:
  - text: "Something to put on my toast."
    kind: category
    targets: [dish-1, jar-1]
    why: "The butter and the jam are the spreads."
  - text: "Pass the Tropicana."
    kind: brand
    targets: [carton-2]
  - text: "Something chilled to drink."
    kind: property
    targets: [carton-1, carton-2]
  - text: "This coffee is way too bitter for me."
    kind: need
    targets: [bowl-2, carton-1]
    why: "Sugar or milk would take the edge off."
  - text: "Coffee or tea, either is fine."
    kind: alternative
    targets: [mug-1, mug-2]
  - text: "A mug, not the blue one."
    kind: negation
    targets: [mug-2]
  - text: "Something to spread the jam with."
    kind: use
    targets: [knife-1]
  - text: "The toast I just buttered, hand it here."
    kind: reference
    targets: [toast-1]
objects:
  - id: bowl-1
    category: bowl
    brand: cheerios
    contents: cereal
    position: [-0.30, 0.20, 0.04]
  - id: carton-1
    category: carton
    contents: milk
    state: cold
    position: [-0.40, 0.45, 0.12]
  - id: carton-2
    category: carton
    brand: tropicana
    contents: orange juice
    state: cold
    position: [-0.28, 0.48, 0.12]
  - id: mug-1
    category: mug
    contents: coffee
    color: blue
    position: [0.30, 0.22, 0.05]
  - id: mug-2
    category: mug
    contents: green tea
    color: white
    position: [0.40, 0.24, 0.05]
  - id: plate-1
    category: plate
    position: [0.00, 0.20, 0.01]
  - id: toast-1
    category: toast
    state: buttered
    rests_on: plate-1
    position: [0.00, 0.20, 0.02]
  - id: dish-1
    category: butter dish
    contents: butter
    position: [0.10, 0.45, 0.03]
  - id: jar-1
    category: jar
    brand: "smucker's"
    contents: strawberry jam
    position: [0.00, 0.48, 0.06]
  - id: bowl-2
    category: bowl
    contents: sugar
    position: [0.22, 0.45, 0.03]
  - id: spoon-1
    category: spoon
    position: [-0.15, 0.12, 0.005]
  - id: knife-1
    category: butter knife
    position: [0.12, 0.12, 0.005]
