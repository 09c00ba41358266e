name: g7a-kitchen-counter
batch: "grounding-r7a"
description: >
  A kitchen counter. There is a cold can of Pepsi, a chilled plastic bottle of
  water, a white mug of hot coffee, a banana, a red apple, a chef's knife lying
  on a wooden cutting board, a jar of Jif peanut butter, a yellow sponge, and a
  glass bowl with an orange in it.
requests:
  - kind: category
    text: could you grab me a piece of fruit?
    targets: [banana-1, apple-1, orange-1]
  - kind: brand
    text: pass the Jif, would you
    targets: [jar-1]
  - kind: property
    text: is there anything here with caffeine in it?
    targets: [can-1, mug-1]
    why: Pepsi and coffee both contain caffeine.
  - kind: need
    text: oh no, I just knocked juice all over the counter
    targets: [sponge-1]
  - kind: negation
    text: something to drink, just not the soda
    targets: [bottle-1, mug-1]
  - kind: use
    text: I need something to slice this loaf
    targets: [knife-1]
  - kind: combined
    text: I'd like something cold to drink that doesn't have any sugar
    targets: [bottle-1]
    why: The Pepsi is cold but sugary; the coffee is hot; the water is chilled and sugar-free.
  - kind: reference
    text: the one sitting in the bowl, hand it over
    targets: [orange-1]
objects:
  - id: can-1
    category: can
    brand: pepsi
    contents: cola
    state: cold
    position: [-0.45, 0.30, 0.06]
  - id: bottle-1
    category: bottle
    contents: water
    material: plastic
    state: cold
    position: [-0.35, 0.42, 0.11]
  - id: mug-1
    category: mug
    contents: coffee
    color: white
    state: hot
    position: [-0.20, 0.20, 0.05]
  - id: banana-1
    category: banana
    position: [0.05, 0.50, 0.02]
  - id: apple-1
    category: apple
    color: red
    position: [0.12, 0.35, 0.04]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.35, 0.25, 0.01]
  - id: knife-1
    category: knife
    kind: chef's knife
    position: [0.35, 0.25, 0.03]
    rests_on: board-1
  - id: jar-1
    category: jar
    brand: jif
    contents: peanut butter
    position: [0.50, 0.55, 0.06]
  - id: sponge-1
    category: sponge
    color: yellow
    position: [0.58, 0.15, 0.02]
  - id: bowl-1
    category: bowl
    material: glass
    position: [-0.05, 0.62, 0.04]
  - id: orange-1
    category: orange
    position: [-0.05, 0.62, 0.06]
    in: bowl-1
