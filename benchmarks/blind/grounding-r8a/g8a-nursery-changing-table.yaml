name: g8a-nursery-changing-table
batch: "grounding-r8a"
description: >
  A changing table in the nursery with a stack of Pampers diapers, a pack of
  Huggies baby wipes, a tube of Desitin diaper cream, a bottle of Johnson's
  baby shampoo, a baby bottle of milk that was just warmed up, an empty baby
  bottle, a pink pacifier, a blue pacifier, a soft stuffed bunny, a rattle, and
  a folded burp cloth.
requests:
  - text: He just spat up all over my shoulder.
    kind: need
    targets: [cloth-1, wipes-1]
    why: the burp cloth is for exactly this, and the wipes would do the job too
  - text: Pacifier, not the pink one.
    kind: negation
    targets: [pacifier-2]
  - text: pass me the Desitin
    kind: brand
    targets: [tube-1]
  - text: I need something to wipe her bottom with.
    kind: use
    targets: [wipes-1]
  - text: Hand me something noisy to keep her busy.
    kind: property
    targets: [rattle-1]
  - text: The bottle you just warmed up, give it here.
    kind: reference
    targets: [bottle-2]
  - text: Can you grab one of her toys?
    kind: category
    targets: [toy-1, rattle-1]
  - text: Either pacifier, I don't care which.
    kind: alternative
    targets: [pacifier-1, pacifier-2]
objects:
  - {id: diaper-1, category: diaper, brand: pampers, arrangement: stack, position: [-0.45, 0.50, 0.08]}
  - {id: wipes-1, category: baby wipes, brand: huggies, position: [-0.30, 0.40, 0.04]}
  - {id: tube-1, category: tube, brand: desitin, contents: diaper cream, position: [-0.20, 0.30, 0.02]}
  - {id: bottle-1, category: bottle, brand: johnson's, contents: baby shampoo, position: [-0.10, 0.55, 0.09]}
  - {id: bottle-2, category: baby bottle, contents: milk, state: warm, position: [0.05, 0.25, 0.08]}
  - {id: bottle-3, category: baby bottle, state: empty, position: [0.12, 0.45, 0.08]}
  - {id: pacifier-1, category: pacifier, color: pink, position: [0.22, 0.18, 0.01]}
  - {id: pacifier-2, category: pacifier, color: blue, position: [0.28, 0.22, 0.01]}
  - {id: toy-1, category: stuffed animal, kind: bunny, texture: soft, position: [0.40, 0.50, 0.08]}
  - {id: rattle-1, category: rattle, position: [0.45, 0.25, 0.02]}
  - {id: cloth-1, category: burp cloth, state: folded, position: [0.55, 0.40, 0.01]}
