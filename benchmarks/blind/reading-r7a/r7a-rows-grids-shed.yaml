name: r7a-rows-grids-shed
batch: "reading-r7a"
style: "rows-grids"
description: >
  On the potting bench there's a row of five terracotta pots. From left to right they hold basil, basil, mint, nothing, and rosemary.
  The third one is cracked.
  Behind the row there's a bag of potting soil with a hand fork stuck in the top of it.
requests:
  - text: the mint
    targets: [pot-3]
  - text: a pot of basil
    targets: [pot-1, pot-2]
  - text: the empty pot
    targets: [pot-4]
  - text: bring me the cracked pot
    targets: [pot-3]
  - text: the second pot from the right
    targets: [pot-4]
  - text: the potting soil
    targets: [bag-1]
  - text: one of the herbs
    targets: [pot-1, pot-2, pot-3, pot-5]
objects:
  - id: pot-1
    category: pot
    material: terracotta
    contents: basil
    position: [-0.40, 0.20, 0.06]
  - id: pot-2
    category: pot
    material: terracotta
    contents: basil
    position: [-0.20, 0.20, 0.06]
  - id: pot-3
    category: pot
    material: terracotta
    contents: mint
    state: cracked
    position: [0.00, 0.20, 0.06]
  - id: pot-4
    category: pot
    material: terracotta
    state: empty
    position: [0.20, 0.20, 0.06]
  - id: pot-5
    category: pot
    material: terracotta
    contents: rosemary
    position: [0.40, 0.20, 0.06]
  - id: bag-1
    category: bag
    contents: potting soil
    position: [0.00, 0.55, 0.15]
  - id: fork-1
    category: hand fork
    position: [0.00, 0.55, 0.30]
    in: bag-1
