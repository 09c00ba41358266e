name: g11a-kitchen-counter
batch: "grounding-r11a"
description: >
  On the kitchen counter there is an ice-cold can of Coke Zero and a warm can
  of Sprite, a glass of orange juice, a mug of hot black coffee, a white bowl
  holding two red apples with a banana lying just to the right of it, a chef's
  knife, a wooden spoon, a roll of paper towels, and a jar of Nutella with its
  lid on.
requests:
  - text: "Could you hand me a piece of fruit?"
    kind: category
    targets: [apple-1, apple-2, banana-1]
  - text: "Pass me the Sprite, please."
    kind: brand
    targets: [can-2]
  - text: "I need a pick-me-up. Anything here with caffeine in it?"
    kind: property
    targets: [can-1, mug-1]
    why: Coke Zero and coffee both have caffeine; Sprite and orange juice do not.
  - text: "Oh no, I just knocked juice all over the floor."
    kind: need
    targets: [paper-towel-1]
  - text: "A fruit that isn't an apple or a banana, if there is one."
    kind: negation
    targets: []
    why: The only fruit on the counter is the two apples and the banana; orange juice is a drink, not a piece of fruit.
  - text: "What can I stir the sauce with?"
    kind: use
    targets: [spoon-1]
  - text: "I'd love something cold to drink, but nothing with sugar."
    kind: combined
    targets: [can-1]
    why: Only the Coke Zero is described as cold, and it is sugar-free.
  - text: "That yellow thing next to the bowl, can I have it?"
    kind: reference
    targets: [banana-1]
objects:
  - id: can-1
    category: can
    brand: "coca-cola"
    product: "coke zero"
    contents: "cola"
    state: "cold"
    position: [-0.45, 0.35, 0.06]
  - id: can-2
    category: can
    brand: "sprite"
    contents: "lemon-lime soda"
    state: "warm"
    position: [-0.35, 0.38, 0.06]
  - id: glass-1
    category: glass
    contents: "orange juice"
    position: [-0.22, 0.30, 0.07]
  - id: mug-1
    category: mug
    contents: "black coffee"
    state: "hot"
    position: [-0.10, 0.25, 0.05]
  - id: bowl-1
    category: bowl
    color: "white"
    position: [0.10, 0.45, 0.04]
  - id: apple-1
    category: apple
    color: "red"
    in: bowl-1
    position: [0.07, 0.45, 0.06]
  - id: apple-2
    category: apple
    color: "red"
    in: bowl-1
    position: [0.13, 0.46, 0.06]
  - id: banana-1
    category: banana
    color: "yellow"
    position: [0.28, 0.44, 0.02]
  - id: knife-1
    category: knife
    kind: "chef's knife"
    position: [0.35, 0.20, 0.01]
  - id: spoon-1
    category: spoon
    material: "wood"
    position: [0.45, 0.22, 0.01]
  - id: paper-towel-1
    category: paper towel roll
    position: [0.52, 0.55, 0.14]
  - id: jar-1
    category: jar
    brand: "nutella"
    contents: "hazelnut spread"
    state: "closed"
    position: [-0.05, 0.55, 0.07]
