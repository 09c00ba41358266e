name: g12a-breakfast-table
batch: "grounding-r12a"
description: >
  A breakfast table: a box of Cheerios, a cold carton of milk, an empty bowl
  with a spoon beside it, a glass of orange juice, a red mug of coffee, a plate
  of toast, a dish of butter, a jar of Smucker's strawberry jam, a bear-shaped
  bottle of honey, a boiled egg in an egg cup and a banana.
requests:
  - text: "can you reach the Smucker's?"
    kind: brand
    targets: [jam-1]
  - text: "what's still cold from the fridge?"
    kind: property
    targets: [milk-1]
    why: Only the milk is described as cold.
  - text: "I'm honestly not awake yet"
    kind: need
    targets: [coffee-1]
  - text: "something for my toast that's not jam"
    kind: negation
    targets: [butter-1, honey-1]
  - text: "pass me that empty one so I can pour my cereal"
    kind: reference
    targets: [bowl-1]
  - text: "I need something to eat my cereal with"
    kind: use
    targets: [spoon-1]
  - text: "the banana or the egg, whichever you can reach"
    kind: alternative
    targets: [banana-1, egg-1]
  - text: "a sweet spread that doesn't come in a jar"
    kind: combined
    targets: [honey-1]
objects:
  - id: cereal-1
    category: cereal box
    brand: cheerios
    position: [-0.45, 0.55, 0.15]
  - id: milk-1
    category: carton
    contents: milk
    state: cold
    position: [-0.30, 0.50, 0.12]
  - id: bowl-1
    category: bowl
    state: empty
    position: [-0.15, 0.20, 0.04]
  - id: spoon-1
    category: spoon
    position: [-0.05, 0.15, 0.005]
  - id: oj-1
    category: glass
    contents: orange juice
    position: [0.10, 0.25, 0.07]
  - id: coffee-1
    category: mug
    contents: coffee
    color: red
    position: [0.20, 0.18, 0.05]
  - id: toast-1
    category: plate
    contents: toast
    position: [0.05, 0.40, 0.02]
  - id: butter-1
    category: dish
    contents: butter
    position: [0.20, 0.45, 0.03]
  - id: jam-1
    category: jar
    brand: smucker's
    contents: strawberry jam
    position: [0.30, 0.50, 0.06]
  - id: honey-1
    category: bottle
    contents: honey
    shape: bear
    position: [0.38, 0.52, 0.07]
  - id: eggcup-1
    category: egg cup
    position: [0.40, 0.25, 0.03]
  - id: egg-1
    category: egg
    state: boiled
    in: eggcup-1
    position: [0.40, 0.25, 0.06]
  - id: banana-1
    category: banana
    position: [0.50, 0.35, 0.02]
