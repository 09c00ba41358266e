name: g6a-nursery-changing-table
batch: "grounding-r6a"
description: >
  A nursery changing table with a pack of Pampers diapers, a pack of Huggies
  baby wipes, a baby bottle of warm formula, a blue pacifier, a yellow
  rattle, a tube of Desitin rash cream, a bottle of Johnson's baby powder, a
  digital thermometer, a brown teddy bear, a clean white onesie and a pink
  blanket.
requests:
  - text: She feels really warm to me. I want to see if she's running a fever.
    kind: need
    targets: [thermometer-1]
  - text: Something warm he can drink, he's starving.
    kind: combined
    targets: [bottle-1]
  - text: Hand me one of her toys.
    kind: category
    targets: [rattle-1, bear-1]
  - text: The Huggies, quick!
    kind: brand
    targets: [pack-2]
  - text: He's bored of the bear. Some other toy?
    kind: negation
    targets: [rattle-1]
  - text: Something I can clean his bottom with.
    kind: use
    targets: [pack-2]
    why: The baby wipes are the thing for cleaning up during a change.
  - text: Pass me that tube, will you?
    kind: reference
    targets: [tube-1]
  - text: Something nice and soft she can snuggle.
    kind: property
    targets: [bear-1, blanket-1]
    why: The teddy bear and the blanket are the soft cuddly things.
objects:
  - id: pack-1
    category: pack
    brand: pampers
    contents: diapers
    position: [-0.4, 0.45, 0.08]
  - id: pack-2
    category: pack
    brand: huggies
    contents: baby wipes
    position: [-0.25, 0.45, 0.04]
  - id: bottle-1
    category: baby bottle
    contents: formula
    state: warm
    position: [-0.1, 0.3, 0.08]
  - id: pacifier-1
    category: pacifier
    color: blue
    position: [0.0, 0.2, 0.01]
  - id: rattle-1
    category: rattle
    color: yellow
    position: [0.1, 0.25, 0.02]
  - id: tube-1
    category: tube
    brand: desitin
    contents: rash cream
    position: [0.2, 0.35, 0.02]
  - id: bottle-2
    category: bottle
    brand: johnson's
    contents: baby powder
    position: [0.28, 0.45, 0.08]
  - id: thermometer-1
    category: thermometer
    kind: digital
    position: [0.35, 0.2, 0.01]
  - id: bear-1
    category: teddy bear
    color: brown
    position: [0.5, 0.5, 0.1]
  - id: onesie-1
    category: onesie
    color: white
    state: clean
    position: [-0.05, 0.55, 0.01]
  - id: blanket-1
    category: blanket
    color: pink
    position: [0.45, 0.2, 0.02]
