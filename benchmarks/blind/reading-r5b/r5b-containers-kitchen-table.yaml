name: r5b-containers-kitchen-table
batch: "reading-r5b"
style: "containers"
description: >
  On the kitchen table there's a jar of honey, a jar of peanut butter with its
  lid off, two tins of tomatoes, and a big pot with the lid on it (leftover chili
  inside, don't eat it cold). A paper bag holds three onions and a bulb of
  garlic. The fruit bowl has two bananas and an orange in it.
requests:
  - text: the honey
    targets: [jar-1]
  - text: a tin of tomatoes
    targets: [tin-1, tin-2]
  - text: an onion
    targets: [onion-1, onion-2, onion-3]
  - text: bring me the chili pot
    targets: [pot-1]
  - text: a banana
    targets: [banana-1, banana-2]
  - text: one of the jars
    targets: [jar-1, jar-2]
  - text: the orange
    targets: [orange-1]
objects:
  - {id: jar-1, category: jar, position: [-0.40, 0.30, 0.06], contents: honey}
  - {id: jar-2, category: jar, position: [-0.32, 0.30, 0.06], contents: peanut butter, lid: "off"}
  - {id: tin-1, category: tin, position: [-0.20, 0.15, 0.05], contents: tomatoes}
  - {id: tin-2, category: tin, position: [-0.12, 0.15, 0.05], contents: tomatoes}
  - {id: pot-1, category: pot, position: [0.05, 0.50, 0.10], size: big, contents: chili}
  - {id: lid-1, category: lid, position: [0.05, 0.50, 0.21], rests_on: pot-1}
  - {id: bag-1, category: bag, position: [0.30, 0.40, 0.10], material: paper}
  - {id: onion-1, category: onion, position: [0.28, 0.40, 0.04], in: bag-1}
  - {id: onion-2, category: onion, position: [0.32, 0.40, 0.04], in: bag-1}
  - {id: onion-3, category: onion, position: [0.30, 0.42, 0.09], in: bag-1}
  - {id: garlic-1, category: garlic, position: [0.30, 0.38, 0.09], in: bag-1}
  - {id: bowl-1, category: bowl, position: [0.25, 0.15, 0.05], kind: fruit}
  - {id: banana-1, category: banana, position: [0.23, 0.15, 0.06], in: bowl-1}
  - {id: banana-2, category: banana, position: [0.25, 0.17, 0.07], in: bowl-1}
  - {id: orange-1, category: orange, position: [0.28, 0.13, 0.06], in: bowl-1}
