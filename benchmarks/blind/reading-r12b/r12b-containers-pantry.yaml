name: r12b-containers-pantry
batch: "reading-r12b"
style: "containers"
description: >
  On the kitchen table: a jar of honey, a jar of peanut butter, and a big pot
  with its lid on, there's leftover soup in it. There's a fruit bowl holding two
  oranges and a pear. A paper bag with a small box of tea bags inside it, and a
  tin of tomatoes.
requests:
  - text: pass the honey
    targets: [jar-1]
  - text: an orange
    targets: [orange-1, orange-2]
  - text: I want the tea
    targets: [box-1]
  - text: warm up the soup, bring me the pot
    targets: [pot-1]
  - text: a jar
    targets: [jar-1, jar-2]
  - text: the tomatoes
    targets: [tin-1]
objects:
  - id: jar-1
    category: jar
    position: [-0.4, 0.3, 0.06]
    contents: honey
  - id: jar-2
    category: jar
    position: [-0.3, 0.32, 0.06]
    contents: peanut butter
  - id: pot-1
    category: pot
    position: [0.0, 0.55, 0.1]
    contents: soup
    size: big
  - id: lid-1
    category: lid
    position: [0.0, 0.55, 0.2]
    rests_on: pot-1
  - id: bowl-1
    category: fruit bowl
    position: [0.3, 0.3, 0.05]
  - id: orange-1
    category: orange
    position: [0.27, 0.29, 0.06]
    in: bowl-1
  - id: orange-2
    category: orange
    position: [0.33, 0.29, 0.06]
    in: bowl-1
  - id: pear-1
    category: pear
    position: [0.3, 0.33, 0.07]
    in: bowl-1
  - id: bag-1
    category: bag
    position: [-0.15, 0.15, 0.08]
    material: paper
  - id: box-1
    category: box
    position: [-0.15, 0.15, 0.04]
    in: bag-1
    contents: tea bags
    size: small
  - id: tin-1
    category: tin
    position: [0.45, 0.6, 0.055]
    contents: tomatoes
