name: r7a-chatty-prose-shed
batch: "reading-r7a"
style: "chatty-prose"
description: >
  Dad's old potting bench in the shed hasn't changed in about twenty years and I kind of love that about it.
  His trowel with the red handle is lying at the front, rusty as anything, and he still refuses to replace it.
  Behind it there's a bag of compost that's been open since spring, and I went in looking for the secateurs and there they were, balanced on top of the compost bag like he'd put them down a minute ago.
  Over on the left is the dented tin watering can, with the green kneeling pad Mum got him for his birthday right beside it.
  He keeps the twine, a big tangled ball of it, in an old tea mug at the back right so it doesn't roll off, which is very him.
requests:
  - text: could you pass me the secateurs
    targets: [secateurs-1]
  - text: the trowel
    targets: [trowel-1]
  - text: I need the twine
    targets: [twine-1]
  - text: get me the watering can
    targets: [watering-can-1]
  - text: the green thing Mum gave him
    targets: [kneeler-1]
  - text: can you get the hose
    targets: []
objects:
  - id: trowel-1
    category: trowel
    handle: red
    state: rusty
    position: [0.05, 0.10, 0.02]
  - id: bag-1
    category: bag
    contents: compost
    state: open
    position: [0.05, 0.45, 0.15]
  - id: secateurs-1
    category: secateurs
    position: [0.05, 0.45, 0.31]
    rests_on: bag-1
  - id: watering-can-1
    category: watering can
    material: tin
    state: dented
    position: [-0.45, 0.40, 0.15]
  - id: kneeler-1
    category: kneeling pad
    color: green
    position: [-0.30, 0.30, 0.02]
  - id: mug-1
    category: mug
    kind: tea
    position: [0.45, 0.65, 0.05]
  - id: twine-1
    category: twine
    state: tangled
    position: [0.45, 0.65, 0.07]
    in: mug-1
