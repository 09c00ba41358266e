name: g14a-breakfast-table
batch: "grounding-r14a"
description: >
  Breakfast is laid out: a box of Cheerios, a carton of Horizon milk, an empty
  bowl and a spoon, a jar of Nutella and a jar of Smucker's strawberry jam. There
  is a butter dish with butter in it, a butter knife, a French press of hot
  coffee, an empty mug, a glass of orange juice, a banana and a bottle of maple
  syrup.
requests:
  - text: "Pass the Nutella."
    kind: brand
    targets: [jar-1]
  - text: "Something I can spread the jam with"
    kind: use
    targets: [knife-1]
  - text: "Got anything to put on my toast?"
    kind: category
    targets: [jar-1, jar-2, dish-1]
    why: Nutella, jam and butter are the usual toast toppings
  - text: "A spread that's not chocolatey"
    kind: combined
    targets: [jar-2, dish-1]
  - text: "Juice, but not orange"
    kind: negation
    targets: []
    why: the orange juice is the only juice
  - text: "The bowl I'm going to pour my cereal into"
    kind: reference
    targets: [bowl-1]
  - text: "Either the syrup or the jam, I don't mind."
    kind: alternative
    targets: [bottle-1, jar-2]
  - text: "Anything dairy?"
    kind: property
    targets: [carton-1, dish-1]
objects:
  - id: box-1
    category: box
    brand: cheerios
    contents: cereal
    position: [-0.40, 0.45, 0.15]
  - id: carton-1
    category: carton
    brand: horizon
    contents: milk
    position: [-0.28, 0.45, 0.12]
  - id: bowl-1
    category: bowl
    state: empty
    position: [-0.30, 0.20, 0.03]
  - id: spoon-1
    category: spoon
    position: [-0.20, 0.15, 0.01]
  - id: jar-1
    category: jar
    brand: nutella
    contents: hazelnut spread
    position: [-0.05, 0.40, 0.06]
  - id: jar-2
    category: jar
    brand: smucker's
    contents: strawberry jam
    position: [0.03, 0.40, 0.06]
  - id: dish-1
    category: butter dish
    contents: butter
    position: [0.10, 0.30, 0.03]
  - id: knife-1
    category: butter knife
    position: [0.12, 0.15, 0.01]
  - id: press-1
    category: french press
    contents: coffee
    state: hot
    position: [0.25, 0.50, 0.12]
  - id: mug-1
    category: mug
    state: empty
    position: [0.28, 0.25, 0.05]
  - id: glass-1
    category: glass
    contents: orange juice
    position: [0.38, 0.25, 0.07]
  - id: banana-1
    category: banana
    position: [0.40, 0.45, 0.02]
  - id: bottle-1
    category: bottle
    contents: maple syrup
    position: [0.45, 0.55, 0.10]
