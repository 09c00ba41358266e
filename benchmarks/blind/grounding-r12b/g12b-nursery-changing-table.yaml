name: g12b-nursery-changing-table
batch: "grounding-r12b"
description: >
  A changing table in a nursery. Along the back are a stack of Pampers diapers, a
  pack of Huggies baby wipes, a tube of Desitin diaper cream, a bottle of
  Johnson's baby powder and a bottle of infant Tylenol. In front are a baby
  bottle half full of formula, a pacifier the baby was sucking on a minute ago,
  a rattle, a small stuffed elephant, a burp cloth and a baby thermometer.
requests:
  - text: she feels like she's burning up, I want to see how bad it is
    kind: need
    targets: [thermometer-1]
  - text: hand me the Desitin, she's got a rash
    kind: brand
    targets: [cream-1]
  - text: give me a toy to keep her busy
    kind: category
    targets: [rattle-1, toy-1]
  - text: any toy except the rattle - it's way too loud at this hour
    kind: negation
    targets: [toy-1]
  - text: something soft for her to hold onto
    kind: property
    targets: [toy-1, cloth-1]
    why: the stuffed elephant and the burp cloth are the soft things you'd hand a baby
  - text: I need something to clean her bottom with
    kind: use
    targets: [wipes-1]
  - text: she's fussing - where's that thing she had in her mouth? give it back to her
    kind: reference
    targets: [pacifier-1]
objects:
  - {id: diaper-1, category: diaper, brand: pampers, state: stack, position: [-0.45, 0.45, 0.06]}
  - {id: wipes-1, category: baby wipes, brand: huggies, position: [-0.28, 0.45, 0.04]}
  - {id: cream-1, category: diaper cream, brand: desitin, position: [-0.12, 0.46, 0.02]}
  - {id: bottle-1, category: bottle, brand: johnson's, contents: baby powder, position: [0.05, 0.47, 0.08]}
  - {id: bottle-3, category: bottle, brand: tylenol, contents: infant pain reliever, position: [0.20, 0.46, 0.05]}
  - {id: bottle-2, category: baby bottle, contents: formula, state: half full, position: [-0.40, 0.15, 0.08]}
  - {id: pacifier-1, category: pacifier, position: [-0.22, 0.12, 0.01]}
  - {id: rattle-1, category: rattle, position: [-0.05, 0.14, 0.02]}
  - {id: toy-1, category: stuffed animal, type: elephant, position: [0.12, 0.15, 0.06]}
  - {id: cloth-1, category: burp cloth, position: [0.30, 0.12, 0.01]}
  - {id: thermometer-1, category: thermometer, position: [0.45, 0.14, 0.01]}
