name: drinks
description: >
  Six drinks stand in a row: a red can of cola, a white cup of coffee, a plastic bottle of
  water, a green mug of tea, a carton of orange juice and a yellow can of lemonade.
requests:
  - text: bring me something to drink
    targets: [cola-1, coffee-1, water-1, tea-1, juice-1, soda-1]
  - text: that caffeinated drink
    targets: [cola-1, coffee-1, tea-1]
  - text: a drink that doesn't come in a can
    targets: [coffee-1, water-1, tea-1, juice-1]
objects:
  - {id: cola-1, category: cola, position: [-0.24, 0.4, 0.06], container: can, color: red}
  - {id: coffee-1, category: coffee, position: [-0.12, 0.4, 0.05], container: cup, color: white}
  - {id: water-1, category: water, position: [0.0, 0.4, 0.1], container: bottle, material: plastic}
  - {id: tea-1, category: tea, position: [0.12, 0.4, 0.05], container: mug, color: green}
  - {id: juice-1, category: orange juice, position: [0.24, 0.4, 0.08], container: carton, color: orange}
  - {id: soda-1, category: lemonade, position: [0.36, 0.4, 0.06], container: can, color: yellow}
