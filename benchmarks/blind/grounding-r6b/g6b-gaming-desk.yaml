name: g6b-gaming-desk
batch: "grounding-r6b"
description: >
  A gaming desk is cluttered with a can of green Monster Energy, a can of Red
  Bull, a bottle of Mountain Dew, a bag of Spicy Sweet Chili Doritos, a
  PlayStation controller, a headset, a mouse, a keyboard, a can of compressed
  air, a bottle of blue Gatorade, a pack of Extra gum and a mug of spicy
  instant ramen.
requests:
  - text: "Grab me an energy drink."
    kind: category
    targets: [can-1, can-2]
  - text: "Toss me the Dew."
    kind: brand
    targets: [bottle-1]
  - text: "The Gatorade or a water, if there is one."
    kind: alternative
    targets: [bottle-2]
    why: There is no water; the Gatorade is the only option.
  - text: "Six hours in and I'm fading fast."
    kind: need
    targets: [can-1, can-2, bottle-1]
    why: Something with caffeine to stay awake.
  - text: "A drink that doesn't have caffeine in it."
    kind: negation
    targets: [bottle-2]
  - text: "Something to blast the crumbs out of my keyboard."
    kind: use
    targets: [can-3]
  - text: "That thing I had on my head a minute ago, pass it back."
    kind: reference
    targets: [headset-1]
  - text: "Something with caffeine that doesn't come in a can."
    kind: combined
    targets: [bottle-1]
objects:
  - id: can-1
    category: can
    brand: monster
    contents: energy drink
    color: green
    position: [-0.45, 0.35, 0.08]
  - id: can-2
    category: can
    brand: red bull
    contents: energy drink
    position: [-0.38, 0.30, 0.06]
  - id: bottle-1
    category: bottle
    brand: mountain dew
    contents: soda
    position: [-0.30, 0.45, 0.12]
  - id: bag-1
    category: bag
    brand: doritos
    contents: chips
    flavor: spicy sweet chili
    position: [-0.15, 0.50, 0.06]
  - id: controller-1
    category: controller
    brand: playstation
    position: [0.00, 0.10, 0.03]
  - id: headset-1
    category: headset
    position: [0.15, 0.45, 0.05]
  - id: mouse-1
    category: mouse
    position: [0.35, 0.20, 0.02]
  - id: keyboard-1
    category: keyboard
    position: [0.05, 0.25, 0.02]
  - id: can-3
    category: can
    contents: compressed air
    position: [0.45, 0.45, 0.10]
  - id: bottle-2
    category: bottle
    brand: gatorade
    contents: sports drink
    color: blue
    position: [0.50, 0.35, 0.12]
  - id: pack-1
    category: pack
    brand: extra
    contents: gum
    position: [0.30, 0.08, 0.01]
  - id: mug-1
    category: mug
    contents: instant ramen
    flavor: spicy
    position: [-0.20, 0.15, 0.05]
