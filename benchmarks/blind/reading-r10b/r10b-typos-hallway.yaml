name: r10b-typos-hallway
batch: "reading-r10b"
style: "typos"
description: >
  Hallway tabel by the door: my car keys, plus the spare hosue keys (the ones
  with the red tag on), my walet, a pile of post with three leters on the
  bottom and a parcle sitting on top, sunglases, the dog lead, and the little
  bowl we chuck loose change into.
requests:
  - text: the car keys
    targets: [keys-1]
  - text: grab the keys
    targets: [keys-1, keys-2]
  - text: can you get the parcel
    targets: [parcel-1]
  - text: a letter
    targets: [letter-1, letter-2, letter-3]
  - text: the dog's lead
    targets: [lead-1]
  - text: my wallet
    targets: [wallet-1]
  - text: some coins for the meter
    targets: [bowl-1]
objects:
  - id: keys-1
    category: keys
    position: [-0.3, 0.2, 0.01]
    kind: car
  - id: keys-2
    category: keys
    position: [-0.2, 0.25, 0.01]
    kind: house
    state: spare
    tag: red
  - id: wallet-1
    category: wallet
    position: [0.0, 0.15, 0.01]
  - id: letter-1
    category: letter
    position: [0.25, 0.4, 0.002]
  - id: letter-2
    category: letter
    position: [0.25, 0.4, 0.005]
    rests_on: letter-1
  - id: letter-3
    category: letter
    position: [0.25, 0.4, 0.008]
    rests_on: letter-2
  - id: parcel-1
    category: parcel
    position: [0.25, 0.4, 0.05]
    rests_on: letter-3
  - id: sunglasses-1
    category: sunglasses
    position: [-0.05, 0.45, 0.02]
  - id: lead-1
    category: dog lead
    position: [0.4, 0.2, 0.01]
  - id: bowl-1
    category: bowl
    position: [-0.35, 0.5, 0.03]
    size: little
    contents: loose change
