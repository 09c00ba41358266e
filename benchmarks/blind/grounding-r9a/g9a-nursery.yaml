name: g9a-nursery
batch: "grounding-r9a"
description: >
  A changing table in the nursery holds a pack of Pampers nappies, a tub of
  baby wipes, a tube of Sudocrem, a baby bottle of warm milk, a pacifier, a
  yellow rubber duck, a blue teddy bear, a pink rattle, and a folded muslin
  cloth.
requests:
  - text: she's got a wet nappy
    kind: need
    targets: [pack-1]
  - text: a toy that isn't the duck
    kind: negation
    targets: [bear-1, rattle-1]
  - text: grab me the Sudocrem
    kind: brand
    targets: [cream-1]
  - text: she's spat up, I need something to wipe her chin
    kind: use
    targets: [wipes-1, cloth-1]
  - text: anything soft and cuddly
    kind: property
    targets: [bear-1]
  - text: the dummy or the rattle, whichever
    kind: alternative
    targets: [pacifier-1, rattle-1]
  - text: something warm for her to drink
    kind: combined
    targets: [bottle-1]
objects:
  - {id: pack-1, category: nappy pack, brand: pampers, position: [-0.40, 0.30, 0.10]}
  - {id: wipes-1, category: baby wipes, position: [-0.25, 0.25, 0.05]}
  - {id: cream-1, category: nappy cream, brand: sudocrem, position: [-0.15, 0.20, 0.04]}
  - {id: bottle-1, category: baby bottle, contents: milk, state: warm, position: [0.00, 0.30, 0.08]}
  - {id: pacifier-1, category: pacifier, position: [0.10, 0.15, 0.01]}
  - {id: duck-1, category: rubber duck, color: yellow, position: [0.20, 0.25, 0.04]}
  - {id: bear-1, category: teddy bear, color: blue, position: [0.30, 0.35, 0.10]}
  - {id: rattle-1, category: rattle, color: pink, position: [0.40, 0.20, 0.02]}
  - {id: cloth-1, category: muslin cloth, state: folded, position: [0.50, 0.30, 0.01]}
