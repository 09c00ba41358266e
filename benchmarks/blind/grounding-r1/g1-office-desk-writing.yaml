name: g1-office-desk-writing
batch: grounding-r1
description: >-
  Office desk. There's a black Sharpie marker, a blue Bic ballpoint pen, a yellow pencil,
  a pad of yellow Post-it notes, a red stapler, an open laptop, and a mug of coffee that has
  gone cold.
requests:
- text: I need to write this down
  targets: [sharpie-1, bic-1, pencil-1]
  kind: need
  why: writing implements; the Post-its are something to write on, not with
- text: a pencil or a Sharpie
  targets: [pencil-1, sharpie-1]
  kind: alternative
- text: the yellow thing you write with
  targets: [pencil-1]
  kind: combined
  why: the Post-its are yellow but you write on them
- text: something to staple these pages
  targets: [stapler-1]
  kind: use
- text: that coffee, it's gone cold, pass it here and I'll reheat it
  targets: [mug-1]
  kind: reference
objects:
- id: sharpie-1
  category: marker
  position: [-0.46, 0.18, 0.01]
  brand: sharpie
  color: black
- id: bic-1
  category: pen
  position: [-0.306, 0.176, 0.01]
  brand: bic
  color: blue
  kind: ballpoint
- id: pencil-1
  category: pencil
  position: [-0.144, 0.227, 0.01]
  color: yellow
- id: postit-1
  category: sticky notes
  position: [-0.016, 0.218, 0.04]
  brand: post-it
  color: yellow
- id: stapler-1
  category: stapler
  position: [0.161, 0.226, 0.04]
  color: red
- id: laptop-1
  category: laptop
  position: [0.316, 0.189, 0.01]
  state: open
- id: mug-1
  category: mug
  position: [0.47, 0.211, 0.05]
  contents: coffee
  temperature: cold
