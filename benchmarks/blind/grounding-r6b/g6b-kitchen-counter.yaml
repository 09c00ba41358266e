name: g6b-kitchen-counter
batch: "grounding-r6b"
description: >
  On the kitchen counter there are two cans just out of the fridge, a Coke Zero
  and a Sprite, a carton of Tropicana orange juice, a ceramic mug of hot black
  coffee, two bananas, a green apple, a chef's knife, a wooden cutting board, a
  jar of Jif peanut butter and a roll of paper towels.
requests:
  - text: "Grab me a soda, would you?"
    kind: category
    targets: [can-1, can-2]
  - text: "Where'd the Jif go? Pass it over."
    kind: brand
    targets: [jar-1]
  - text: "Is there anything here with caffeine in it?"
    kind: property
    targets: [can-1, mug-1]
    why: Coke Zero and coffee have caffeine; Sprite and orange juice do not.
  - text: "Oh no, I just knocked my juice glass over onto the floor."
    kind: need
    targets: [towel-1]
  - text: "I'd like some fruit, just not a banana."
    kind: negation
    targets: [apple-1]
  - text: "What can I chop these onions on?"
    kind: use
    targets: [board-1]
  - text: "Something cold to drink that doesn't have any sugar."
    kind: combined
    targets: [can-1]
    why: Both cans are cold but Sprite has sugar; the coffee is hot and the juice has sugar.
  - text: "An apple or a banana, I'm not fussy."
    kind: alternative
    targets: [apple-1, banana-1, banana-2]
objects:
  - id: can-1
    category: can
    brand: coca-cola
    product: coke zero
    contents: cola
    state: cold
    position: [-0.30, 0.25, 0.06]
  - id: can-2
    category: can
    brand: sprite
    contents: lemon-lime soda
    state: cold
    position: [-0.20, 0.27, 0.06]
  - id: carton-1
    category: carton
    brand: tropicana
    contents: orange juice
    position: [-0.05, 0.35, 0.12]
  - id: mug-1
    category: mug
    contents: coffee
    material: ceramic
    state: hot
    position: [0.10, 0.20, 0.05]
  - id: banana-1
    category: banana
    position: [0.25, 0.30, 0.02]
  - id: banana-2
    category: banana
    position: [0.27, 0.33, 0.02]
  - id: apple-1
    category: apple
    color: green
    position: [0.35, 0.18, 0.04]
  - id: knife-1
    category: knife
    kind: chef's knife
    position: [0.02, 0.08, 0.01]
  - id: board-1
    category: cutting board
    material: wood
    position: [0.15, 0.45, 0.01]
  - id: jar-1
    category: jar
    brand: jif
    contents: peanut butter
    position: [0.40, 0.40, 0.06]
  - id: towel-1
    category: paper towel roll
    position: [0.52, 0.30, 0.12]
