name: g11a-dining-table
batch: "grounding-r11a"
description: >
  The dining table after dinner: a bottle of red wine, three wine glasses
  (two still have wine in them, one is empty), a jug of water, a bread basket
  with two rolls left in it, a salt shaker and a pepper grinder, a butter
  dish, a dirty dinner plate in front of the person asking, a steak knife,
  and a cloth napkin.
requests:
  - text: "Pass the salt or the pepper, I'm not fussy."
    kind: alternative
    targets: [salt-shaker-1, pepper-grinder-1]
  - text: "Could I have a glass that hasn't got wine in it?"
    kind: negation
    targets: [glass-3]
  - text: "Is there any bread left?"
    kind: category
    targets: [roll-1, roll-2]
  - text: "I've got sauce all over my fingers."
    kind: need
    targets: [napkin-1]
  - text: "Something alcoholic, please."
    kind: property
    targets: [bottle-1, glass-1, glass-2]
  - text: "I'm finished with mine, can you clear it away?"
    kind: reference
    targets: [plate-1]
    why: Mine refers to the dirty plate the speaker ate from.
  - text: "This steak is tough. What can I cut it with?"
    kind: use
    targets: [knife-1]
  - text: "Something to put on my roll that isn't salt."
    kind: combined
    targets: [butter-dish-1]
objects:
  - id: bottle-1
    category: bottle
    contents: "red wine"
    position: [0.00, 0.55, 0.15]
  - id: glass-1
    category: wine glass
    contents: "red wine"
    position: [-0.30, 0.35, 0.09]
  - id: glass-2
    category: wine glass
    contents: "red wine"
    position: [0.30, 0.40, 0.09]
  - id: glass-3
    category: wine glass
    state: "empty"
    position: [0.15, 0.30, 0.09]
  - id: jug-1
    category: jug
    contents: "water"
    position: [-0.15, 0.60, 0.12]
  - id: basket-1
    category: bread basket
    position: [0.35, 0.60, 0.05]
  - id: roll-1
    category: bread roll
    in: basket-1
    position: [0.33, 0.60, 0.07]
  - id: roll-2
    category: bread roll
    in: basket-1
    position: [0.38, 0.61, 0.07]
  - id: salt-shaker-1
    category: salt shaker
    position: [-0.05, 0.45, 0.05]
  - id: pepper-grinder-1
    category: pepper grinder
    position: [0.05, 0.45, 0.08]
  - id: butter-dish-1
    category: butter dish
    contents: "butter"
    position: [0.20, 0.50, 0.03]
  - id: plate-1
    category: plate
    state: "dirty"
    position: [0.00, 0.18, 0.01]
  - id: knife-1
    category: knife
    kind: "steak knife"
    position: [0.15, 0.15, 0.01]
  - id: napkin-1
    category: napkin
    material: "cloth"
    position: [-0.18, 0.15, 0.01]
