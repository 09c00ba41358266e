name: g1-office-supplies-pile
batch: grounding-r1
description: >-
  Office desk covered in supplies: a red Swingline stapler, a box of staples, a staple remover,
  a box of paper clips, a pad of pink Post-it notes, a pad of yellow Post-it notes, an orange
  Sharpie highlighter, a red Bic pen, a blue Bic pen and a pencil sharpener.
requests:
- text: a Bic, not the red one
  targets: [bic-blue]
  kind: negation
- text: something to hold these papers together
  targets: [stapler-1, clips-1]
  kind: use
  why: the stapler or the paper clips; the loose box of staples needs the stapler
- text: the Sharpie
  targets: [highlighter-1]
  kind: brand
- text: the pink sticky notes
  targets: [postit-pink]
  kind: combined
- text: a pencil
  targets: []
  kind: category
  why: there is a pencil sharpener but no pencil
objects:
- id: stapler-1
  category: stapler
  position: [-0.476, 0.215, 0.04]
  brand: swingline
  color: red
- id: staples-1
  category: box
  position: [-0.333, 0.184, 0.07]
  contents: staples
- id: remover-1
  category: staple remover
  position: [-0.179, 0.178, 0.04]
- id: clips-1
  category: box
  position: [-0.009, 0.206, 0.07]
  contents: paper clips
- id: postit-pink
  category: sticky notes
  position: [0.18, 0.194, 0.04]
  brand: post-it
  color: pink
- id: postit-yellow
  category: sticky notes
  position: [0.328, 0.215, 0.04]
  brand: post-it
  color: yellow
- id: highlighter-1
  category: highlighter
  position: [0.483, 0.186, 0.04]
  brand: sharpie
  color: orange
- id: bic-red
  category: pen
  position: [-0.49, 0.418, 0.01]
  brand: bic
  color: red
- id: bic-blue
  category: pen
  position: [-0.338, 0.41, 0.01]
  brand: bic
  color: blue
- id: sharpener-1
  category: pencil sharpener
  position: [-0.174, 0.414, 0.04]
