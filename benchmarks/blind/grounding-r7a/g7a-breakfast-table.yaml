name: g7a-breakfast-table
batch: "grounding-r7a"
description: >
  A breakfast table. There is a box of plain Cheerios, a cold carton of milk, a
  glass of chilled orange juice, an empty cereal bowl, a spoon, a plate with a
  slice of toast on it, a jar of Smucker's strawberry jam, a butter dish, a
  banana, a mug of coffee, a bottle of maple syrup and a plate of pancakes.
requests:
  - kind: category
    text: is there any fruit?
    targets: [banana-1]
    why: Orange juice is a drink, not a piece of fruit.
  - kind: brand
    text: where's the Smucker's got to?
    targets: [jar-1]
  - kind: property
    text: I'd like something cold
    targets: [carton-1, glass-1]
  - kind: need
    text: I want cereal but I've got nothing to pour it into
    targets: [bowl-1]
  - kind: negation
    text: anything to drink besides coffee?
    targets: [glass-1, carton-1]
  - kind: reference
    text: is that toast for me? pass it over
    targets: [toast-1]
  - kind: alternative
    text: butter or jam, for my toast
    targets: [dish-1, jar-1]
  - kind: combined
    text: something sweet to pour on my pancakes, not the jam
    targets: [bottle-1]
objects:
  - id: box-1
    category: cereal box
    brand: cheerios
    kind: plain
    position: [-0.45, 0.55, 0.15]
  - id: carton-1
    category: carton
    contents: milk
    state: cold
    position: [-0.30, 0.50, 0.10]
  - id: glass-1
    category: glass
    contents: orange juice
    state: cold
    position: [-0.15, 0.30, 0.06]
  - id: bowl-1
    category: bowl
    state: empty
    position: [-0.05, 0.15, 0.03]
  - id: spoon-1
    category: spoon
    position: [0.05, 0.12, 0.01]
  - id: plate-1
    category: plate
    position: [0.20, 0.20, 0.01]
  - id: toast-1
    category: toast
    position: [0.20, 0.20, 0.02]
    rests_on: plate-1
  - id: jar-1
    category: jar
    brand: smucker's
    contents: strawberry jam
    position: [0.30, 0.45, 0.05]
  - id: dish-1
    category: butter dish
    contents: butter
    position: [0.40, 0.35, 0.03]
  - id: banana-1
    category: banana
    position: [0.50, 0.55, 0.02]
  - id: mug-1
    category: mug
    contents: coffee
    position: [0.45, 0.15, 0.05]
  - id: bottle-1
    category: bottle
    contents: maple syrup
    position: [0.10, 0.55, 0.09]
  - id: plate-2
    category: plate
    contents: pancakes
    position: [0.00, 0.40, 0.03]
