name: g11b-coffee-station
batch: "grounding-r11b"
description: >
  An office coffee station: a red mug of black coffee, a clean white mug, a
  Starbucks cup with a latte in it, a carton of Oatly oat milk, a jar of sugar,
  a box of Splenda packets, a teaspoon, a box of Twinings Earl Grey tea bags,
  an electric kettle that just boiled, and a pack of Oreos.
requests:
  - text: "Is there any tea?"
    kind: category
    targets: [box-2]
  - text: "Anything with caffeine? I'm dragging today."
    kind: property
    targets: [mug-1, cup-1, box-2]
    why: "Coffee, the latte and Earl Grey all have caffeine."
  - text: "Ugh, this coffee is way too bitter."
    kind: need
    targets: [jar-1, box-1, carton-1]
    why: "Sugar, Splenda or milk would all soften it."
  - text: "Anything I can stir this with?"
    kind: use
    targets: [spoon-1]
  - text: "That latte's mine, can you pass it?"
    kind: reference
    targets: [cup-1]
  - text: "Some sweetener, but not the artificial stuff."
    kind: negation
    targets: [jar-1]
  - text: "Oat milk or sugar, whichever's nearer."
    kind: alternative
    targets: [carton-1, jar-1]
  - text: "A clean mug, not the red one."
    kind: combined
    targets: [mug-2]
objects:
  - id: mug-1
    category: mug
    contents: black coffee
    color: red
    position: [-0.35, 0.20, 0.05]
  - id: mug-2
    category: mug
    color: white
    state: clean
    position: [-0.25, 0.22, 0.05]
  - id: cup-1
    category: cup
    brand: "starbucks"
    contents: latte
    position: [-0.10, 0.15, 0.07]
  - id: carton-1
    category: carton
    brand: "oatly"
    contents: oat milk
    position: [0.05, 0.40, 0.10]
  - id: jar-1
    category: jar
    contents: sugar
    position: [0.15, 0.35, 0.06]
  - id: box-1
    category: box
    brand: "splenda"
    contents: sweetener packets
    position: [0.22, 0.30, 0.04]
  - id: spoon-1
    category: teaspoon
    position: [0.00, 0.12, 0.01]
  - id: box-2
    category: box
    brand: "twinings"
    contents: tea bags
    flavor: earl grey
    position: [0.35, 0.35, 0.04]
  - id: kettle-1
    category: kettle
    kind: electric
    state: hot
    position: [-0.30, 0.50, 0.12]
  - id: pack-1
    category: pack
    brand: "oreo"
    contents: cookies
    position: [0.40, 0.15, 0.03]
