name: g6b-coffee-station
batch: "grounding-r6b"
description: >
  The office coffee station has a red mug of hot black coffee, a white mug of
  hot green tea, a Starbucks iced latte in a plastic cup, a carton of Oatly oat
  milk, a bowl of sugar packets, a jar of honey, a box of Splenda, a wooden
  stirrer, a teaspoon, a croissant on a plate, a blueberry muffin on another
  plate and a stack of napkins.
requests:
  - text: "Anything iced? It's boiling in here."
    kind: property
    targets: [cup-1]
  - text: "Could you pass the Splenda?"
    kind: brand
    targets: [box-1]
  - text: "I need a sweetener for this."
    kind: category
    targets: [bowl-1, jar-1, box-1]
  - text: "A pastry, please. I'm off croissants this week."
    kind: negation
    targets: [muffin-1]
  - text: "The tea or the black coffee, doesn't matter which."
    kind: alternative
    targets: [mug-1, mug-2]
  - text: "What can I stir my coffee with?"
    kind: use
    targets: [stirrer-1, spoon-1]
  - text: "A hot drink without any caffeine."
    kind: combined
    targets: []
    why: Both hot drinks, coffee and green tea, contain caffeine.
  - text: "That muffin, is it blueberry? Slide it over."
    kind: reference
    targets: [muffin-1]
objects:
  - id: mug-1
    category: mug
    color: red
    contents: coffee
    state: hot
    position: [-0.40, 0.20, 0.05]
  - id: mug-2
    category: mug
    color: white
    contents: green tea
    state: hot
    position: [-0.30, 0.22, 0.05]
  - id: cup-1
    category: cup
    material: plastic
    brand: starbucks
    contents: iced latte
    state: cold
    position: [-0.18, 0.25, 0.08]
  - id: carton-1
    category: carton
    brand: oatly
    contents: oat milk
    position: [-0.05, 0.45, 0.12]
  - id: bowl-1
    category: bowl
    contents: sugar packets
    position: [0.05, 0.30, 0.03]
  - id: jar-1
    category: jar
    contents: honey
    position: [0.12, 0.38, 0.06]
  - id: box-1
    category: box
    brand: splenda
    contents: sweetener packets
    position: [0.18, 0.30, 0.04]
  - id: stirrer-1
    category: stirrer
    material: wood
    position: [0.05, 0.10, 0.00]
  - id: spoon-1
    category: teaspoon
    position: [0.10, 0.12, 0.01]
  - id: plate-1
    category: plate
    position: [0.28, 0.20, 0.01]
  - id: croissant-1
    category: croissant
    rests_on: plate-1
    position: [0.28, 0.20, 0.04]
  - id: plate-2
    category: plate
    position: [0.42, 0.22, 0.01]
  - id: muffin-1
    category: muffin
    flavor: blueberry
    rests_on: plate-2
    position: [0.42, 0.22, 0.05]
  - id: napkin-1
    category: napkin
    quantity: stack
    position: [0.52, 0.40, 0.02]
