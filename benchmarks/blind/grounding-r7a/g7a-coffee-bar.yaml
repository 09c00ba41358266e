name: g7a-coffee-bar
batch: "grounding-r7a"
description: >
  The coffee corner in an office kitchenette. There is a Keurig machine, a box
  of Starbucks K-Cups, a jar of sugar, a box of Twinings Earl Grey tea bags, a
  carton of Oatly oat milk, a carton of half-and-half, a clean white mug, a blue
  mug of hot coffee, a dirty green mug, a cup of wooden stir sticks, a spoon, a
  box of Splenda packets and a honey bear.
requests:
  - kind: category
    text: grab me a mug
    targets: [mug-1, mug-2, mug-3]
  - kind: brand
    text: is that the Oatly? pass it over
    targets: [carton-1]
  - kind: negation
    text: milk, but not the dairy kind
    targets: [carton-1]
  - kind: need
    text: I really need a caffeine hit before this meeting
    targets: [mug-2, box-1, box-2]
    why: The hot coffee, the coffee pods and the Earl Grey tea all have caffeine.
  - kind: use
    text: hand me something I can stir this with
    targets: [spoon-1, cup-1]
  - kind: alternative
    text: honey or sugar for my tea
    targets: [bottle-1, jar-1]
  - kind: reference
    text: that dirty one, give it to me and I'll wash it
    targets: [mug-3]
  - kind: combined
    text: a clean mug, but not the white one
    targets: []
    why: The white mug is the only clean one; the blue has coffee in it and the green is dirty.
objects:
  - id: machine-1
    category: coffee maker
    brand: keurig
    position: [-0.45, 0.55, 0.18]
  - id: box-1
    category: box
    brand: starbucks
    contents: k-cups
    position: [-0.25, 0.55, 0.06]
  - id: jar-1
    category: jar
    contents: sugar
    position: [-0.10, 0.50, 0.06]
  - id: box-2
    category: box
    brand: twinings
    contents: earl grey tea bags
    position: [0.05, 0.55, 0.04]
  - id: carton-1
    category: carton
    brand: oatly
    contents: oat milk
    position: [0.20, 0.50, 0.10]
  - id: carton-2
    category: carton
    contents: half-and-half
    position: [0.30, 0.50, 0.07]
  - id: mug-1
    category: mug
    color: white
    state: clean
    position: [-0.20, 0.20, 0.05]
  - id: mug-2
    category: mug
    color: blue
    contents: coffee
    state: hot
    position: [0.00, 0.20, 0.05]
  - id: mug-3
    category: mug
    color: green
    state: dirty
    position: [0.20, 0.20, 0.05]
  - id: cup-1
    category: cup
    contents: wooden stir sticks
    position: [0.40, 0.35, 0.05]
  - id: spoon-1
    category: spoon
    position: [0.35, 0.15, 0.01]
  - id: box-3
    category: box
    brand: splenda
    contents: sweetener packets
    position: [0.50, 0.40, 0.03]
  - id: bottle-1
    category: honey bear
    contents: honey
    position: [0.50, 0.55, 0.08]
