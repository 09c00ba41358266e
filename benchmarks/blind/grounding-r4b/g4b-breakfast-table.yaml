name: g4b-breakfast-table
batch: "grounding-r4b"
description: >
  A breakfast table. There is a white mug of hot coffee, a glass of orange
  juice, a carton of whole milk, a box of Cheerios, an empty cereal bowl, a
  banana, a green apple, a jar of Nutella, a tub of butter, a butter knife, a
  small jar of honey, and a plate with two slices of toast on it.
requests:
  - text: "Could you grab me a piece of fruit?"
    kind: category
    targets: [banana-1, apple-1]
  - text: "Pass the Nutella, would you?"
    kind: brand
    targets: [jar-1]
  - text: "Is anything on here still hot?"
    kind: property
    targets: [mug-1]
    why: "Only the coffee is described as hot."
  - text: "I'm barely awake, I need something to get me going."
    kind: need
    targets: [mug-1]
    why: "Coffee is the caffeinated pick-me-up."
  - text: "I'd like a drink, just not the coffee."
    kind: negation
    targets: [glass-1, carton-1]
  - text: "What can I spread this butter with?"
    kind: use
    targets: [knife-1]
  - text: "Honey or Nutella, whichever's closer."
    kind: alternative
    targets: [jar-2, jar-1]
  - text: "Something sweet for my toast, but nothing chocolatey."
    kind: combined
    targets: [jar-2]
    why: "Honey is sweet; Nutella is chocolate; butter is not sweet."
objects:
  - id: mug-1
    category: mug
    contents: coffee
    color: white
    state: hot
    position: [-0.30, 0.15, 0.05]
  - id: glass-1
    category: glass
    contents: orange juice
    position: [-0.15, 0.20, 0.06]
  - id: carton-1
    category: carton
    contents: milk
    kind: whole
    position: [0.05, 0.45, 0.10]
  - id: box-1
    category: box
    contents: cereal
    brand: cheerios
    position: [0.20, 0.55, 0.15]
  - id: bowl-1
    category: bowl
    state: empty
    position: [0.10, 0.20, 0.03]
  - id: banana-1
    category: banana
    position: [0.40, 0.35, 0.02]
  - id: apple-1
    category: apple
    color: green
    position: [0.45, 0.25, 0.04]
  - id: jar-1
    category: jar
    contents: hazelnut spread
    brand: nutella
    position: [-0.05, 0.40, 0.05]
  - id: tub-1
    category: tub
    contents: butter
    position: [-0.20, 0.40, 0.03]
  - id: knife-1
    category: butter knife
    position: [-0.05, 0.10, 0.01]
  - id: jar-2
    category: jar
    contents: honey
    size: small
    position: [-0.35, 0.45, 0.04]
  - id: plate-1
    category: plate
    position: [0.25, 0.12, 0.01]
  - id: toast-1
    category: toast
    position: [0.22, 0.12, 0.02]
    rests_on: plate-1
  - id: toast-2
    category: toast
    position: [0.28, 0.12, 0.03]
    rests_on: plate-1
