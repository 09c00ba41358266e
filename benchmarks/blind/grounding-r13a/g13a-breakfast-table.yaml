name: g13a-breakfast-table
batch: "grounding-r13a"
description: >
  A breakfast table with a box of Cheerios, a carton of milk, an empty cereal
  bowl with a spoon beside it, a jar of Skippy peanut butter, a jar of
  strawberry jam, a plate with two slices of toast, a butter dish with
  butter in it, a butter knife, a glass of orange juice, a mug of hot tea and
  a banana.
requests:
  - text: "Could you pass me one of the spreads?"
    kind: category
    targets: [jar-1, jar-2, dish-1]
  - text: "The Skippy, please."
    kind: brand
    targets: [jar-1]
  - text: "I'm absolutely starving."
    kind: need
    targets: [box-1, toast-1, toast-2, banana-1]
    why: "anything ready to eat on its own"
  - text: "Juice or tea, I don't mind which."
    kind: alternative
    targets: [glass-1, mug-1]
  - text: "Something to spread that's nut-free — Sam's allergic."
    kind: negation
    targets: [jar-2, dish-1]
  - text: "What can I spread the butter with?"
    kind: use
    targets: [knife-1]
  - text: "Hand me the bowl I'm going to pour the Cheerios into."
    kind: reference
    targets: [bowl-1]
  - text: "Is there any coffee?"
    kind: category
    targets: []
    why: "there's tea and juice but no coffee"
objects:
  - id: box-1
    category: box
    brand: cheerios
    contents: cereal
    position: [-0.45, 0.6, 0.15]
  - id: carton-1
    category: carton
    contents: milk
    position: [-0.3, 0.6, 0.12]
  - id: bowl-1
    category: bowl
    state: empty
    position: [-0.25, 0.3, 0.04]
  - id: spoon-1
    category: spoon
    position: [-0.15, 0.28, 0.01]
  - id: jar-1
    category: jar
    brand: skippy
    contents: peanut butter
    position: [0.0, 0.55, 0.06]
  - id: jar-2
    category: jar
    contents: jam
    flavor: strawberry
    position: [0.08, 0.55, 0.06]
  - id: plate-1
    category: plate
    position: [0.1, 0.25, 0.01]
  - id: toast-1
    category: toast
    position: [0.08, 0.25, 0.02]
    rests_on: plate-1
  - id: toast-2
    category: toast
    position: [0.12, 0.26, 0.03]
    rests_on: toast-1
  - id: dish-1
    category: butter dish
    contents: butter
    position: [0.25, 0.45, 0.03]
  - id: knife-1
    category: butter knife
    position: [0.2, 0.2, 0.01]
  - id: glass-1
    category: glass
    contents: orange juice
    position: [0.35, 0.3, 0.07]
  - id: mug-1
    category: mug
    contents: tea
    state: hot
    position: [0.45, 0.35, 0.05]
  - id: banana-1
    category: banana
    position: [0.5, 0.6, 0.02]
