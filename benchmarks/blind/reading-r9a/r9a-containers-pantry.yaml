name: r9a-containers-pantry
batch: "reading-r9a"
style: "containers"
description: >
  On the kitchen table: a jar of honey, a jar of strawberry jam, and a big wooden box with two tea tins
  inside it, one green tea and one earl grey. A saucepan with its lid on, soup inside. A paper bag holding
  four oranges. The small blue bowl has a single egg in it.
requests:
  - text: the honey
    targets: [jar-1]
  - text: a jar
    targets: [jar-1, jar-2]
  - text: the earl grey
    targets: [tin-2]
  - text: an orange
    targets: [orange-1, orange-2, orange-3, orange-4]
  - text: the egg
    targets: [egg-1]
  - text: the saucepan
    targets: [pan-1]
  - text: the pot lid
    targets: [lid-1]
objects:
  - id: jar-1
    category: jar
    position: [-0.45, 0.30, 0.06]
    contents: honey
  - id: jar-2
    category: jar
    position: [-0.35, 0.30, 0.06]
    contents: jam
    flavor: strawberry
  - id: box-1
    category: box
    position: [-0.05, 0.45, 0.06]
    material: wooden
    size: big
  - id: tin-1
    category: tin
    position: [-0.10, 0.45, 0.07]
    in: box-1
    contents: tea
    kind: green tea
  - id: tin-2
    category: tin
    position: [0.00, 0.45, 0.07]
    in: box-1
    contents: tea
    kind: earl grey
  - id: pan-1
    category: saucepan
    position: [0.30, 0.45, 0.07]
    contents: soup
  - id: lid-1
    category: lid
    position: [0.30, 0.45, 0.14]
    rests_on: pan-1
  - id: bag-1
    category: paper bag
    position: [0.35, 0.15, 0.08]
  - id: orange-1
    category: orange
    position: [0.33, 0.14, 0.04]
    in: bag-1
  - id: orange-2
    category: orange
    position: [0.37, 0.14, 0.04]
    in: bag-1
  - id: orange-3
    category: orange
    position: [0.33, 0.17, 0.04]
    in: bag-1
  - id: orange-4
    category: orange
    position: [0.37, 0.17, 0.11]
    in: bag-1
  - id: bowl-1
    category: bowl
    position: [0.0, 0.12, 0.03]
    color: blue
    size: small
  - id: egg-1
    category: egg
    position: [0.0, 0.12, 0.04]
    in: bowl-1
