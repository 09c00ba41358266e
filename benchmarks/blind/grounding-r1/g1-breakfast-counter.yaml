name: g1-breakfast-counter
batch: grounding-r1
description: >-
  Breakfast counter: a jar of Nutella, a jar of Skippy peanut butter, a jar of strawberry
  jam, a loaf of sliced bread, a butter knife, a carton of Tropicana orange juice, a carton
  of milk, a box of Cheerios and a mug of hot tea.
requests:
- text: something sweet to spread on toast
  targets: [nutella-1, jam-1]
  kind: combined
  why: peanut butter is usually thought of as savoury rather than sweet
- text: something with caffeine
  targets: [tea-1]
  kind: property
- text: a drink that isn't hot
  targets: [oj-1, milk-1]
  kind: negation
- text: something to spread the jam with
  targets: [butterknife-1]
  kind: use
- text: a cup of coffee
  targets: []
  kind: category
  why: there is tea but no coffee
objects:
- id: nutella-1
  category: jar
  position: [-0.474, 0.196, 0.06]
  brand: nutella
  contents: hazelnut spread
- id: skippy-1
  category: jar
  position: [-0.316, 0.201, 0.06]
  brand: skippy
  contents: peanut butter
- id: jam-1
  category: jar
  position: [-0.148, 0.228, 0.06]
  contents: jam
  flavor: strawberry
- id: bread-1
  category: bread
  position: [-0.014, 0.191, 0.04]
  kind: loaf
  state: sliced
- id: butterknife-1
  category: knife
  position: [0.158, 0.221, 0.01]
  kind: butter
- id: oj-1
  category: carton
  position: [0.324, 0.194, 0.1]
  brand: tropicana
  contents: orange juice
- id: milk-1
  category: carton
  position: [0.499, 0.195, 0.1]
  contents: milk
- id: cheerios-1
  category: box
  position: [-0.481, 0.388, 0.07]
  brand: cheerios
  contents: cereal
- id: tea-1
  category: mug
  position: [-0.331, 0.412, 0.05]
  contents: tea
  temperature: hot
