name: g8b-breakfast-table
batch: "grounding-r8b"
description: >
  A breakfast table with a box of Cheerios, a jug of milk, a bowl of cereal
  the user has just poured the milk over, a glass of orange juice and the
  Tropicana carton it was poured from, a mug of hot coffee, a plate of toast, a
  jar of Smucker's strawberry jam, a butter dish, a banana, a spoon, a butter
  knife and a bottle of maple syrup.
requests:
  - text: "Slide the cereal I just poured the milk on over to me, it's getting soggy."
    kind: reference
    targets: [bowl-1]
  - text: "Pass the Smucker's."
    kind: brand
    targets: [jar-1]
  - text: "Something sweet to spread on my toast."
    kind: combined
    targets: [jar-1]
    why: Jam is the sweet spread; butter is not sweet and syrup is not a spread.
  - text: "Anything warm to drink?"
    kind: property
    targets: [mug-1]
  - text: "A spread that isn't jam."
    kind: negation
    targets: [dish-1]
  - text: "I'd like a piece of fruit."
    kind: category
    targets: [banana-1]
  - text: "Is there any yogurt left?"
    kind: category
    targets: []
    why: There is no yogurt on the table.
  - text: "Juice or coffee, either's good."
    kind: alternative
    targets: [glass-1, carton-1, mug-1]
objects:
  - id: box-1
    category: box
    brand: cheerios
    contents: cereal
    position: [-0.45, 0.45, 0.15]
  - id: jug-1
    category: jug
    contents: milk
    position: [-0.30, 0.40, 0.10]
  - id: bowl-1
    category: bowl
    contents: cereal with milk
    position: [-0.15, 0.15, 0.04]
  - id: glass-1
    category: glass
    contents: orange juice
    position: [0.05, 0.20, 0.06]
  - id: carton-1
    category: carton
    brand: tropicana
    contents: orange juice
    position: [0.10, 0.45, 0.12]
  - id: mug-1
    category: mug
    contents: coffee
    state: hot
    position: [0.20, 0.15, 0.05]
  - id: plate-1
    category: plate
    contents: toast
    position: [0.30, 0.25, 0.02]
  - id: jar-1
    category: jar
    brand: smucker's
    contents: strawberry jam
    position: [0.40, 0.40, 0.06]
  - id: dish-1
    category: butter dish
    contents: butter
    position: [0.45, 0.30, 0.03]
  - id: banana-1
    category: banana
    position: [-0.40, 0.20, 0.02]
  - id: spoon-1
    category: spoon
    position: [-0.05, 0.10, 0.01]
  - id: knife-1
    category: knife
    kind: butter knife
    position: [0.35, 0.12, 0.01]
  - id: bottle-1
    category: bottle
    contents: maple syrup
    position: [0.50, 0.45, 0.10]
