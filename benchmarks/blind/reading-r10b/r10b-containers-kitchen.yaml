name: r10b-containers-kitchen
batch: "reading-r10b"
style: "containers"
description: >
  On the kitchen table: a saucepan of leftover soup with its lid on, at the
  back. The fruit bowl in the middle has three apples in it, two green and
  one red, plus a banana. There's a jar of honey and a jar of strawberry jam
  side by side on the left. A paper bag on the right with two onions inside.
  And my son's lunchbox, closed, with a sandwich and another red apple in it.
requests:
  - text: can I have an apple
    targets: [apple-1, apple-2, apple-3, apple-4]
  - text: a red apple
    targets: [apple-3, apple-4]
  - text: the soup
    targets: [pan-1]
  - text: the honey
    targets: [jar-1]
  - text: pass me the lid
    targets: [lid-1]
  - text: an onion
    targets: [onion-1, onion-2]
  - text: the sandwich
    targets: [sandwich-1]
objects:
  - id: pan-1
    category: saucepan
    position: [0.0, 0.75, 0.07]
    contents: soup
  - id: lid-1
    category: lid
    position: [0.0, 0.75, 0.15]
    rests_on: pan-1
  - id: bowl-1
    category: fruit bowl
    position: [0.0, 0.4, 0.05]
  - id: apple-1
    category: apple
    position: [-0.04, 0.4, 0.06]
    in: bowl-1
    color: green
  - id: apple-2
    category: apple
    position: [0.04, 0.4, 0.06]
    in: bowl-1
    color: green
  - id: apple-3
    category: apple
    position: [0.0, 0.44, 0.06]
    in: bowl-1
    color: red
  - id: banana-1
    category: banana
    position: [0.0, 0.36, 0.08]
    in: bowl-1
  - id: jar-1
    category: jar
    position: [-0.4, 0.4, 0.06]
    contents: honey
  - id: jar-2
    category: jar
    position: [-0.32, 0.4, 0.06]
    contents: jam
    flavor: strawberry
  - id: bag-1
    category: paper bag
    position: [0.4, 0.4, 0.08]
  - id: onion-1
    category: onion
    position: [0.39, 0.4, 0.04]
    in: bag-1
  - id: onion-2
    category: onion
    position: [0.41, 0.41, 0.04]
    in: bag-1
  - id: lunchbox-1
    category: lunchbox
    position: [0.2, 0.15, 0.04]
    state: closed
    owner: son
  - id: sandwich-1
    category: sandwich
    position: [0.18, 0.15, 0.03]
    in: lunchbox-1
  - id: apple-4
    category: apple
    position: [0.24, 0.15, 0.04]
    in: lunchbox-1
    color: red
