name: g10a-birthday-party
batch: "grounding-r10a"
description: >
  A birthday party table: a chocolate cake with unlit candles on it, a cake
  knife, a stack of paper plates, a bowl of Doritos, a bowl of pretzels, a
  two-liter bottle of Dr Pepper, a two-liter bottle of Sprite Zero, a pitcher
  of lemonade that Grandma just brought out, a lighter, and a pack of napkins.
requests:
  - text: Time to do the candles. What can I light them with?
    kind: use
    targets: [lighter-1]
  - text: Who wants Dr Pepper? Hand it here.
    kind: brand
    targets: [bottle-1]
  - text: A soda with no sugar in it.
    kind: combined
    targets: [bottle-2]
  - text: Something salty to munch on.
    kind: property
    targets: [bowl-1, bowl-2]
  - text: My fingers are orange from the Doritos.
    kind: need
    targets: [napkins-1]
  - text: Grab me a plate.
    kind: category
    targets: [plates-1]
  - text: Cake or chips, whichever's closer.
    kind: alternative
    targets: [cake-1, bowl-1]
  - text: Pour me some of whatever Grandma just brought out.
    kind: reference
    targets: [pitcher-1]
objects:
  - id: cake-1
    category: cake
    flavor: chocolate
    position: [0.00, 0.45, 0.06]
  - id: knife-1
    category: knife
    kind: cake
    position: [0.12, 0.30, 0.01]
  - id: plates-1
    category: plate
    material: paper
    quantity: stack
    position: [-0.40, 0.20, 0.03]
  - id: bowl-1
    category: bowl
    contents: tortilla chips
    brand: doritos
    position: [-0.25, 0.35, 0.05]
  - id: bowl-2
    category: bowl
    contents: pretzels
    position: [-0.15, 0.30, 0.05]
  - id: bottle-1
    category: bottle
    brand: dr pepper
    contents: soda
    size: 2
    position: [0.25, 0.55, 0.16]
  - id: bottle-2
    category: bottle
    brand: sprite
    kind: zero sugar
    contents: soda
    size: 2
    position: [0.33, 0.55, 0.16]
  - id: pitcher-1
    category: pitcher
    contents: lemonade
    position: [0.45, 0.45, 0.12]
  - id: lighter-1
    category: lighter
    position: [0.20, 0.20, 0.01]
  - id: napkins-1
    category: napkin
    quantity: pack
    position: [-0.45, 0.45, 0.02]
