name: g1-kids-table-snacks
batch: grounding-r1
description: >-
  Kids' snack table: a box of Goldfish crackers, a pack of Oreos, a banana, a cup of applesauce,
  a fruit punch Capri Sun, a small carton of chocolate milk, a plastic spoon, and a red sippy
  cup of water.
requests:
- text: something to eat the applesauce with
  targets: [spoon-1]
  kind: use
- text: a drink that isn't milk
  targets: [caprisun-1, sippy-1]
  kind: negation
- text: a piece of fruit
  targets: [banana-1]
  kind: category
  why: applesauce is made from fruit but is not a piece of fruit
- text: a cookie
  targets: [oreos-1]
  kind: category
  why: Goldfish are crackers
- text: the Capri Sun or the chocolate milk
  targets: [caprisun-1, chocmilk-1]
  kind: alternative
objects:
- id: goldfish-1
  category: box
  position: [-0.492, 0.218, 0.07]
  brand: goldfish
  contents: crackers
- id: oreos-1
  category: pack
  position: [-0.305, 0.204, 0.04]
  brand: oreo
  contents: cookies
- id: banana-1
  category: banana
  position: [-0.167, 0.185, 0.04]
- id: applesauce-1
  category: cup
  position: [-0.002, 0.223, 0.04]
  contents: applesauce
- id: caprisun-1
  category: pouch
  position: [0.169, 0.181, 0.04]
  brand: capri sun
  flavor: fruit punch
- id: chocmilk-1
  category: carton
  position: [0.327, 0.185, 0.1]
  contents: milk
  flavor: chocolate
  size: small
- id: spoon-1
  category: spoon
  position: [0.485, 0.211, 0.01]
  material: plastic
- id: sippy-1
  category: sippy cup
  position: [-0.465, 0.397, 0.04]
  color: red
  contents: water
