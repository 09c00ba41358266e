name: g8b-kitchen-counter
batch: "grounding-r8b"
description: >
  A kitchen counter with a cold can of Coca-Cola and a can of Sprite, a white
  mug of hot coffee, a bottle of olive oil, a banana, a red apple and a green
  apple, a bread knife lying on a wooden cutting board, a jar of honey, and a
  yellow sponge over by the sink.
requests:
  - text: "Could you grab me a soda?"
    kind: category
    targets: [can-1, can-2]
  - text: "Pass the Sprite, would you."
    kind: brand
    targets: [can-2]
  - text: "I need something with caffeine in it, I'm fading."
    kind: property
    targets: [can-1, mug-1]
    why: Coke and coffee both have caffeine; Sprite has none.
  - text: "Ugh, I just knocked juice everywhere."
    kind: need
    targets: [sponge-1]
    why: A spill needs wiping up, and the sponge is the only thing for that.
  - text: "Some fruit, but not the banana."
    kind: negation
    targets: [apple-1, apple-2]
  - text: "That board under the knife needs a wash, bring it over here."
    kind: reference
    targets: [board-1]
  - text: "An apple or the banana, whichever's closer."
    kind: alternative
    targets: [apple-1, apple-2, banana-1]
  - text: "What can I sweeten my tea with?"
    kind: use
    targets: [jar-1]
    why: Honey is the only sweetener on the counter.
objects:
  - id: can-1
    category: can
    brand: coca-cola
    contents: cola
    color: red
    temperature: cold
    position: [-0.35, 0.30, 0.06]
  - id: can-2
    category: can
    brand: sprite
    contents: lemon-lime soda
    position: [-0.27, 0.32, 0.06]
  - id: mug-1
    category: mug
    contents: coffee
    color: white
    state: hot
    position: [-0.10, 0.20, 0.05]
  - id: bottle-1
    category: bottle
    contents: olive oil
    position: [0.05, 0.45, 0.14]
  - id: banana-1
    category: banana
    position: [0.15, 0.25, 0.02]
  - id: apple-1
    category: apple
    color: red
    position: [0.24, 0.22, 0.04]
  - id: apple-2
    category: apple
    color: green
    position: [0.30, 0.28, 0.04]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.10, 0.05, 0.01]
  - id: knife-1
    category: knife
    kind: bread knife
    position: [0.10, 0.05, 0.025]
    rests_on: board-1
  - id: jar-1
    category: jar
    contents: honey
    position: [0.40, 0.42, 0.06]
  - id: sponge-1
    category: sponge
    color: yellow
    position: [0.55, 0.35, 0.02]
