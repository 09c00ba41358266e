name: g4b-office-kitchenette
batch: "grounding-r4b"
description: >
  An office kitchenette counter. There is a black mug of hot coffee, a dirty
  white mug, a jar of Nescafe instant coffee, a box of Lipton tea bags, a
  carton of Oatly oat milk, a bowl of sugar packets, a kettle that has just
  boiled, a spoon, a Starbucks cup of lukewarm latte, a box of Dunkin' donuts,
  a sponge, an overripe banana, and a bottle of Dawn dish soap.
requests:
  - text: "That dirty mug is mine. Pass it, I'll wash it."
    kind: reference
    targets: [mug-2]
  - text: "Something to scrub a mug with."
    kind: use
    targets: [sponge-1]
  - text: "Is that Oatly? Hand it here."
    kind: brand
    targets: [carton-1]
  - text: "A hot drink, please."
    kind: category
    targets: [mug-1, cup-1]
    why: "Coffee, and the latte, which is a hot drink even if it has cooled a bit."
  - text: "I skipped breakfast and I'm wilting."
    kind: need
    targets: [box-2, banana-1]
    why: "The donuts and the banana are the food."
  - text: "Coffee, just not the Starbucks one."
    kind: negation
    targets: [mug-1, jar-1]
    why: "The mug of coffee, or the instant coffee to make some."
  - text: "Tea or instant, I'll make my own."
    kind: alternative
    targets: [box-1, jar-1]
  - text: "Anything with sugar in it?"
    kind: property
    targets: [box-2, bowl-1, banana-1]
    why: "Donuts, sugar packets and a ripe banana are all sugary."
objects:
  - id: mug-1
    category: mug
    contents: coffee
    color: black
    state: hot
    position: [-0.30, 0.15, 0.05]
  - id: mug-2
    category: mug
    color: white
    state: dirty
    position: [-0.15, 0.20, 0.05]
  - id: jar-1
    category: jar
    contents: instant coffee
    brand: nescafe
    position: [-0.40, 0.45, 0.07]
  - id: box-1
    category: box
    contents: tea bags
    brand: lipton
    position: [-0.25, 0.50, 0.05]
  - id: carton-1
    category: carton
    contents: oat milk
    brand: oatly
    position: [0.00, 0.50, 0.10]
  - id: bowl-1
    category: bowl
    contents: sugar packets
    position: [0.10, 0.30, 0.03]
  - id: kettle-1
    category: kettle
    contents: water
    state: just boiled
    position: [0.35, 0.55, 0.12]
  - id: spoon-1
    category: spoon
    position: [0.00, 0.10, 0.01]
  - id: cup-1
    category: paper cup
    contents: latte
    brand: starbucks
    state: lukewarm
    position: [0.20, 0.15, 0.07]
  - id: box-2
    category: box
    contents: donuts
    brand: "dunkin'"
    position: [0.40, 0.25, 0.05]
  - id: sponge-1
    category: sponge
    position: [0.50, 0.10, 0.02]
  - id: banana-1
    category: banana
    state: overripe
    position: [0.25, 0.40, 0.02]
  - id: bottle-1
    category: bottle
    contents: dish soap
    brand: dawn
    position: [0.55, 0.45, 0.10]
