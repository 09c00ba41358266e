name: g1-craft-sewing-table
batch: grounding-r1
description: >-
  Sewing table: a tomato-shaped pincushion, a spool of red thread, a spool of white thread,
  a pair of fabric scissors, a seam ripper, a soft tape measure, a metal thimble, a pack of
  needles and a piece of blue cotton fabric.
requests:
- text: something sharp
  targets: [scissors-1, ripper-1, needles-1]
  kind: property
- text: thread that isn't white
  targets: [thread-red]
  kind: negation
- text: something to measure my waist
  targets: [tapemeasure-1]
  kind: use
- text: I sewed this seam wrong and need to undo it
  targets: [ripper-1]
  kind: need
  why: the seam ripper is the tool for it; scissors risk cutting the fabric
- text: the needles or the thimble
  targets: [needles-1, thimble-1]
  kind: alternative
objects:
- id: pincushion-1
  category: pincushion
  position: [-0.482, 0.179, 0.04]
  shape: tomato
- id: thread-red
  category: spool
  position: [-0.315, 0.192, 0.04]
  contents: thread
  color: red
- id: thread-white
  category: spool
  position: [-0.157, 0.204, 0.04]
  contents: thread
  color: white
- id: scissors-1
  category: scissors
  position: [-0.01, 0.21, 0.04]
  kind: fabric
- id: ripper-1
  category: seam ripper
  position: [0.154, 0.22, 0.04]
- id: tapemeasure-1
  category: tape measure
  position: [0.331, 0.19, 0.04]
  kind: soft
- id: thimble-1
  category: thimble
  position: [0.461, 0.207, 0.04]
  material: metal
- id: needles-1
  category: pack
  position: [-0.469, 0.373, 0.04]
  contents: needles
- id: fabric-1
  category: fabric
  position: [-0.306, 0.378, 0.04]
  color: blue
  material: cotton
