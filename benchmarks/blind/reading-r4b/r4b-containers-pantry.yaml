name: r4b-containers-pantry
batch: "reading-r4b"
style: "containers"
description: >
  On the counter there's a jar of honey, a jar of peanut butter with its lid off
  (the lid's lying just beside it), and a big saucepan with the lid on, which has
  last night's rice in it. The fruit bowl has two bananas and an orange in it.
  There's also a paper bag of mushrooms, a tin of chickpeas, and a mug with the
  teabag still sitting in it.
requests:
  - text: the honey
    targets: [jar-1]
  - text: the rice
    targets: [pan-1]
  - text: grab me a banana
    targets: [banana-1, banana-2]
  - text: the fruit bowl
    targets: [bowl-1]
  - text: a lid
    targets: [lid-1, lid-2]
  - text: the chickpeas
    targets: [tin-1]
  - text: the mug
    targets: [mug-1]
objects:
  - {id: jar-1, category: jar, contents: honey, position: [-0.45, 0.50, 0.06]}
  - {id: jar-2, category: jar, contents: peanut butter, state: lid off, position: [-0.30, 0.50, 0.06]}
  - {id: lid-1, category: lid, position: [-0.22, 0.46, 0.01]}
  - {id: pan-1, category: saucepan, size: big, contents: rice, position: [0.05, 0.60, 0.07]}
  - {id: lid-2, category: lid, rests_on: pan-1, position: [0.05, 0.60, 0.145]}
  - {id: bowl-1, category: bowl, kind: fruit, position: [0.35, 0.45, 0.05]}
  - {id: banana-1, category: banana, in: bowl-1, position: [0.33, 0.45, 0.05]}
  - {id: banana-2, category: banana, in: bowl-1, position: [0.36, 0.47, 0.06]}
  - {id: orange-1, category: orange, in: bowl-1, position: [0.39, 0.42, 0.05]}
  - {id: bag-1, category: bag, material: paper, contents: mushrooms, position: [-0.10, 0.25, 0.06]}
  - {id: tin-1, category: tin, contents: chickpeas, position: [0.20, 0.20, 0.055]}
  - {id: mug-1, category: mug, position: [0.45, 0.15, 0.05]}
  - {id: teabag-1, category: teabag, in: mug-1, position: [0.45, 0.15, 0.03]}
