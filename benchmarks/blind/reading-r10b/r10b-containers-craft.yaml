name: r10b-containers-craft
batch: "reading-r10b"
style: "containers"
description: >
  The old biscuit tin on my craft table doesn't have biscuits in it, sadly.
  Its lid is off, leaning against the side, and inside there's a spool of
  white thread and a little plastic box holding pins and my thimble. Next to
  the tin, a jam jar full of paintbrushes. A mug with three pencils standing
  in it, one red, one blue and one plain. And a zip bag of beads at the front.
requests:
  - text: where are the pins
    targets: [box-1]
  - text: the thimble
    targets: [thimble-1]
  - text: give me a pencil
    targets: [pencil-1, pencil-2, pencil-3]
  - text: the white thread
    targets: [spool-1]
  - text: the beads
    targets: [bag-1]
  - text: the biscuit tin
    targets: [tin-1]
  - text: a paintbrush
    targets: [jar-1]
objects:
  - id: tin-1
    category: biscuit tin
    position: [-0.2, 0.5, 0.05]
    state: old
  - id: lid-1
    category: lid
    position: [-0.35, 0.5, 0.06]
  - id: spool-1
    category: spool
    position: [-0.23, 0.5, 0.03]
    in: tin-1
    contents: thread
    color: white
  - id: box-1
    category: box
    position: [-0.16, 0.5, 0.02]
    in: tin-1
    material: plastic
    size: little
    contents: pins
  - id: thimble-1
    category: thimble
    position: [-0.16, 0.5, 0.02]
    in: box-1
  - id: jar-1
    category: jam jar
    position: [0.05, 0.5, 0.07]
    contents: paintbrushes
  - id: mug-1
    category: mug
    position: [0.3, 0.45, 0.05]
  - id: pencil-1
    category: pencil
    position: [0.29, 0.45, 0.1]
    in: mug-1
    color: red
  - id: pencil-2
    category: pencil
    position: [0.3, 0.46, 0.1]
    in: mug-1
    color: blue
  - id: pencil-3
    category: pencil
    position: [0.31, 0.44, 0.1]
    in: mug-1
    color: plain
  - id: bag-1
    category: bag
    position: [0.0, 0.15, 0.01]
    kind: zip
    contents: beads
