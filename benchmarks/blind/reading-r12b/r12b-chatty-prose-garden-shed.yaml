name: r12b-chatty-prose-garden-shed
batch: "reading-r12b"
style: "chatty-prose"
description: >
  So Dad's potting bench in the shed, bear with me, it's chaos, he calls it a
  system. On the left there's a stack of four little terracotta pots, the ones he
  bought for the basil that never came up, and a pair of green gardening gloves
  has been chucked on top of them, still muddy from Saturday. His watering can is
  there too, the old metal one, which he swears leaks but refuses to replace on
  principle. A bag of compost is slumped against the back wall. Somewhere in the
  middle you'll find his secateurs, the red-handled ones, and a ball of twine
  that the cat has clearly had a go at. And, of course, a mug of tea gone stone
  cold, because he always makes one, takes it out there and forgets it. Mum says
  he only goes out there to hide, which, to be fair.
requests:
  - text: the gardening gloves
    targets: [glove-1, glove-2]
  - text: can I have one of those terracotta pots
    targets: [pot-1, pot-2, pot-3, pot-4]
  - text: the pot right at the bottom
    targets: [pot-1]
  - text: bring Dad his tea
    targets: [mug-1]
  - text: pass the secateurs
    targets: [secateurs-1]
  - text: the compost
    targets: [bag-1]
objects:
  - id: pot-1
    category: pot
    position: [-0.4, 0.35, 0.05]
    material: terracotta
    size: little
  - id: pot-2
    category: pot
    position: [-0.4, 0.35, 0.07]
    rests_on: pot-1
    material: terracotta
    size: little
  - id: pot-3
    category: pot
    position: [-0.4, 0.35, 0.09]
    rests_on: pot-2
    material: terracotta
    size: little
  - id: pot-4
    category: pot
    position: [-0.4, 0.35, 0.11]
    rests_on: pot-3
    material: terracotta
    size: little
  - id: glove-1
    category: glove
    position: [-0.42, 0.35, 0.17]
    rests_on: pot-4
    color: green
    state: muddy
  - id: glove-2
    category: glove
    position: [-0.38, 0.36, 0.18]
    rests_on: pot-4
    color: green
    state: muddy
  - id: can-1
    category: watering can
    position: [-0.15, 0.55, 0.15]
    material: metal
    state: old
  - id: bag-1
    category: bag
    position: [0.3, 0.8, 0.15]
    contents: compost
  - id: secateurs-1
    category: secateurs
    position: [0.02, 0.3, 0.015]
    handle_color: red
  - id: twine-1
    category: twine
    position: [0.15, 0.4, 0.04]
  - id: mug-1
    category: mug
    position: [0.35, 0.2, 0.05]
    contents: tea
    state: cold
