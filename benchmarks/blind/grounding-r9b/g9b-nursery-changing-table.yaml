name: g9b-nursery-changing-table
batch: "grounding-r9b"
description: >
  A changing table in a nursery. There is a stack of Pampers diapers, a pack of
  Huggies baby wipes, a tube of Desitin diaper cream, and a bottle of Johnson's
  baby lotion. A baby bottle of warm milk stands next to a pink pacifier and a
  blue pacifier. A soft stuffed rabbit, a rattle, and a folded white onesie are
  at the back, with a dirty onesie balled up in the corner.
requests:
  - text: a pacifier, the pink or the blue, either one
    kind: alternative
    targets: [pacifier-1, pacifier-2]
  - text: hand me the Desitin
    kind: brand
    targets: [tube-1]
  - text: she's fussing, I think she's hungry
    kind: need
    targets: [bottle-2]
  - text: something soft she can cuddle
    kind: property
    targets: [rabbit-1]
  - text: a clean onesie, not that one
    kind: combined
    targets: [onesie-1]
  - text: that one's soiled, toss it in the hamper for me
    kind: reference
    targets: [onesie-2]
  - text: something to wipe her bottom with
    kind: use
    targets: [wipes-1]
objects:
  - {id: diapers-1, category: diapers, brand: pampers, position: [-0.35, 0.30, 0.08]}
  - {id: wipes-1, category: baby wipes, brand: huggies, position: [-0.20, 0.20, 0.03]}
  - {id: tube-1, category: diaper cream, brand: desitin, position: [-0.05, 0.15, 0.02]}
  - {id: bottle-1, category: bottle, brand: johnson's, contents: baby lotion, position: [0.05, 0.25, 0.08]}
  - {id: bottle-2, category: baby bottle, contents: milk, state: warm, position: [0.20, 0.15, 0.08]}
  - {id: pacifier-1, category: pacifier, color: pink, position: [0.28, 0.10, 0.01]}
  - {id: pacifier-2, category: pacifier, color: blue, position: [0.33, 0.10, 0.01]}
  - {id: rabbit-1, category: stuffed animal, kind: rabbit, position: [-0.10, 0.45, 0.08]}
  - {id: rattle-1, category: rattle, position: [0.10, 0.45, 0.02]}
  - {id: onesie-1, category: onesie, color: white, state: clean, position: [0.25, 0.45, 0.02]}
  - {id: onesie-2, category: onesie, state: dirty, position: [0.45, 0.50, 0.03]}
