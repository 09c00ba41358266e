name: r9a-containers-craft
batch: "reading-r9a"
style: "containers"
description: >
  Craft table: a shoebox full of ribbons at the back, a mason jar of buttons, a plastic tub holding
  two rolls of washi tape (one striped, one dotted) and a bag of googly eyes. The glue gun is in its
  own little basket. A mug of pencils sits at the front.
requests:
  - text: the striped washi tape
    targets: [tape-1]
  - text: washi tape
    targets: [tape-1, tape-2]
  - text: the buttons
    targets: [jar-1]
  - text: the glue gun
    targets: [gun-1]
  - text: the mug
    targets: [mug-1]
  - text: the googly eyes
    targets: [bag-1]
objects:
  - id: box-1
    category: shoebox
    position: [0.0, 0.60, 0.06]
    contents: ribbons
  - id: jar-1
    category: mason jar
    position: [-0.30, 0.35, 0.07]
    contents: buttons
  - id: tub-1
    category: tub
    position: [0.20, 0.35, 0.05]
    material: plastic
  - id: tape-1
    category: washi tape
    position: [0.17, 0.35, 0.04]
    in: tub-1
    pattern: striped
  - id: tape-2
    category: washi tape
    position: [0.23, 0.35, 0.04]
    in: tub-1
    pattern: dotted
  - id: bag-1
    category: bag
    position: [0.20, 0.37, 0.06]
    in: tub-1
    contents: googly eyes
  - id: basket-1
    category: basket
    position: [0.45, 0.30, 0.05]
    size: little
  - id: gun-1
    category: glue gun
    position: [0.45, 0.30, 0.07]
    in: basket-1
  - id: mug-1
    category: mug
    position: [0.0, 0.10, 0.05]
    contents: pencils
