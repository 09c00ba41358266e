name: g5a-breakfast-table
batch: "grounding-r5a"
description: >
  The breakfast table has a box of Cheerios, a cold carton of 2% milk, an
  empty cereal bowl, a spoon, a jar of Nutella, a plate with two slices of dry
  toast, a butter knife, a mug of hot black coffee, a glass of apple juice, a
  banana, a bottle of maple syrup, and a chilled strawberry Chobani yogurt.
requests:
  - text: "Pass the cereal?"
    kind: category
    targets: [box-1]
  - text: "Is that the Chobani? Hand it over."
    kind: brand
    targets: [yogurt-1]
  - text: "I need something with caffeine or I'm not going to make it."
    kind: property
    targets: [mug-1]
  - text: "This toast is so dry it's like eating cardboard."
    kind: need
    targets: [jar-1]
    why: Nutella is the spread on the table; maple syrup is not a usual toast topping and there is no butter.
  - text: "A drink that isn't coffee, please."
    kind: negation
    targets: [glass-1, carton-1]
  - text: "Nutella or syrup, either's fine."
    kind: alternative
    targets: [jar-1, bottle-1]
  - text: "I'm about to pour my cereal into that, can you slide it over?"
    kind: reference
    targets: [bowl-1]
    why: The empty cereal bowl is the thing cereal gets poured into.
  - text: "Something cold and dairy."
    kind: combined
    targets: [carton-1, yogurt-1]
objects:
  - id: box-1
    category: cereal box
    brand: cheerios
    contents: cereal
    position: [-0.45, 0.55, 0.15]
  - id: carton-1
    category: carton
    contents: milk
    kind: 2%
    state: cold
    position: [-0.32, 0.50, 0.12]
  - id: bowl-1
    category: bowl
    state: empty
    position: [-0.15, 0.20, 0.04]
  - id: spoon-1
    category: spoon
    position: [-0.05, 0.15, 0.005]
  - id: jar-1
    category: jar
    brand: nutella
    contents: chocolate hazelnut spread
    position: [0.05, 0.45, 0.06]
  - id: plate-1
    category: plate
    position: [0.15, 0.22, 0.01]
  - id: toast-1
    category: toast
    state: dry
    rests_on: plate-1
    position: [0.13, 0.22, 0.02]
  - id: toast-2
    category: toast
    state: dry
    rests_on: plate-1
    position: [0.17, 0.23, 0.02]
  - id: knife-1
    category: knife
    kind: butter knife
    position: [0.26, 0.15, 0.005]
  - id: mug-1
    category: mug
    contents: black coffee
    state: hot
    position: [0.35, 0.30, 0.05]
  - id: glass-1
    category: glass
    contents: apple juice
    position: [0.42, 0.40, 0.06]
  - id: banana-1
    category: banana
    position: [0.30, 0.55, 0.02]
  - id: bottle-1
    category: bottle
    contents: maple syrup
    position: [-0.05, 0.55, 0.09]
  - id: yogurt-1
    category: yogurt
    brand: chobani
    flavor: strawberry
    state: chilled
    position: [0.45, 0.20, 0.04]
