name: r9b-containers-kitchen
batch: "reading-r9b"
style: "containers"
description: >
  On the stove-side counter there's a pot with its lid on, and inside the pot are three potatoes.
  A jar of honey and a jar of jam stand next to it. There's a fruit bowl holding two oranges and
  a small paper bag, and inside the bag are some cherries. A mug with a teabag in it is at the front.
requests:
  - text: a potato
    targets: [potato-1, potato-2, potato-3]
  - text: the honey
    targets: [jar-1]
  - text: a jar
    targets: [jar-1, jar-2]
  - text: an orange
    targets: [orange-1, orange-2]
  - text: the cherries
    targets: [cherries-1]
  - text: the teabag
    targets: [teabag-1]
objects:
  - {id: pot-1, category: pot, position: [-0.3, 0.4, 0.08]}
  - {id: lid-1, category: lid, rests_on: pot-1, position: [-0.3, 0.4, 0.17]}
  - {id: potato-1, category: potato, in: pot-1, position: [-0.32, 0.4, 0.04]}
  - {id: potato-2, category: potato, in: pot-1, position: [-0.28, 0.4, 0.04]}
  - {id: potato-3, category: potato, in: pot-1, position: [-0.3, 0.43, 0.04]}
  - {id: jar-1, category: jar, contents: honey, position: [-0.1, 0.4, 0.06]}
  - {id: jar-2, category: jar, contents: jam, position: [0.0, 0.4, 0.06]}
  - {id: bowl-1, category: fruit bowl, position: [0.25, 0.35, 0.05]}
  - {id: orange-1, category: orange, in: bowl-1, position: [0.22, 0.35, 0.07]}
  - {id: orange-2, category: orange, in: bowl-1, position: [0.28, 0.35, 0.07]}
  - {id: bag-1, category: paper bag, size: small, in: bowl-1, position: [0.25, 0.38, 0.08]}
  - {id: cherries-1, category: cherries, in: bag-1, position: [0.25, 0.38, 0.08]}
  - {id: mug-1, category: mug, position: [0.05, 0.1, 0.05]}
  - {id: teabag-1, category: teabag, in: mug-1, position: [0.05, 0.1, 0.04]}
