name: g6a-kitchen-counter
batch: "grounding-r6a"
description: >
  On the kitchen counter: a red can of Coca-Cola and a green can of Sprite,
  a bottle of Tropicana orange juice, a mug of hot coffee, a banana, a red
  apple and a green apple, a bread knife lying on a wooden cutting board, a
  jar of Jif peanut butter, and a sponge near the sink.
requests:
  - text: Could you grab me a piece of fruit?
    kind: category
    targets: [banana-1, apple-1, apple-2]
  - text: Pass me the Sprite, would you?
    kind: brand
    targets: [can-2]
  - text: I need something with caffeine in it or I won't survive this morning.
    kind: property
    targets: [can-1, mug-1]
    why: Coca-Cola and coffee both contain caffeine; Sprite and orange juice do not.
  - text: Oops, I just knocked juice all over the counter.
    kind: need
    targets: [sponge-1]
  - text: An apple, but not the red one.
    kind: negation
    targets: [apple-2]
  - text: What can I spread this peanut butter with?
    kind: use
    targets: [knife-1]
    why: The bread knife is the only utensil on the counter.
  - text: Something fizzy that isn't a cola.
    kind: combined
    targets: [can-2]
    why: Sprite is a lemon-lime soda; the juice is not fizzy.
  - text: That coffee's going to go cold, hand it here.
    kind: reference
    targets: [mug-1]
objects:
  - id: can-1
    category: can
    brand: coca-cola
    contents: cola
    color: red
    position: [-0.45, 0.35, 0.06]
  - id: can-2
    category: can
    brand: sprite
    contents: lemon-lime soda
    color: green
    position: [-0.35, 0.38, 0.06]
  - id: bottle-1
    category: bottle
    brand: tropicana
    contents: orange juice
    position: [-0.2, 0.45, 0.12]
  - id: mug-1
    category: mug
    contents: coffee
    state: hot
    position: [0.05, 0.2, 0.05]
  - id: banana-1
    category: banana
    position: [0.2, 0.3, 0.02]
  - id: apple-1
    category: apple
    color: red
    position: [0.3, 0.25, 0.04]
  - id: apple-2
    category: apple
    color: green
    position: [0.37, 0.3, 0.04]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.1, 0.5, 0.01]
  - id: knife-1
    category: knife
    kind: bread knife
    position: [0.1, 0.5, 0.025]
    rests_on: board-1
  - id: jar-1
    category: jar
    brand: jif
    contents: peanut butter
    position: [-0.1, 0.25, 0.06]
  - id: sponge-1
    category: sponge
    position: [0.5, 0.55, 0.02]
