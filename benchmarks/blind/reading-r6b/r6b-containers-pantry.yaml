name: r6b-containers-pantry
batch: "reading-r6b"
style: "containers"
description: >
  On the pantry counter there's a jar of honey and a jar of peanut butter at the
  back, with two tins of tomatoes beside them. In front sits a wooden bowl with
  three apples and a banana in it. Over on the right is a pot of soup with its
  lid on. A paper bag on the left holds two onions, and there's a lunchbox with
  a sandwich inside and a clementine sitting on its lid.
requests:
  - text: the honey
    targets: [jar-1]
  - text: a tin of tomatoes
    targets: [tin-1, tin-2]
  - text: an apple
    targets: [apple-1, apple-2, apple-3]
  - text: the sandwich
    targets: [sandwich-1]
  - text: an onion
    targets: [onion-1, onion-2]
  - text: the lid off the pot
    targets: [lid-1]
  - text: a piece of fruit
    targets: [apple-1, apple-2, apple-3, banana-1, clementine-1]
objects:
  - id: jar-1
    category: jar
    position: [-0.10, 0.60, 0.06]
    contents: honey
  - id: jar-2
    category: jar
    position: [0.00, 0.60, 0.06]
    contents: peanut butter
  - id: tin-1
    category: tin
    position: [0.10, 0.60, 0.055]
    contents: tomatoes
  - id: tin-2
    category: tin
    position: [0.18, 0.60, 0.055]
    contents: tomatoes
  - id: bowl-1
    category: bowl
    position: [0.00, 0.20, 0.05]
    material: wood
  - id: apple-1
    category: apple
    position: [-0.04, 0.19, 0.06]
    in: bowl-1
  - id: apple-2
    category: apple
    position: [0.03, 0.18, 0.06]
    in: bowl-1
  - id: apple-3
    category: apple
    position: [0.00, 0.24, 0.06]
    in: bowl-1
  - id: banana-1
    category: banana
    position: [0.00, 0.20, 0.09]
    in: bowl-1
  - id: pot-1
    category: pot
    position: [0.42, 0.35, 0.09]
    contents: soup
  - id: lid-1
    category: lid
    position: [0.42, 0.35, 0.19]
    rests_on: pot-1
  - id: bag-1
    category: paper bag
    position: [-0.42, 0.35, 0.10]
  - id: onion-1
    category: onion
    position: [-0.43, 0.35, 0.04]
    in: bag-1
  - id: onion-2
    category: onion
    position: [-0.41, 0.36, 0.10]
    in: bag-1
  - id: lunchbox-1
    category: lunchbox
    position: [-0.25, 0.15, 0.04]
  - id: sandwich-1
    category: sandwich
    position: [-0.25, 0.15, 0.03]
    in: lunchbox-1
  - id: clementine-1
    category: clementine
    position: [-0.25, 0.15, 0.11]
    rests_on: lunchbox-1
