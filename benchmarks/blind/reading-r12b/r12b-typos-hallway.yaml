name: r12b-typos-hallway
batch: "reading-r12b"
style: "typos"
description: >
  Hall tabel by the frnot door: my car keys, the house keys on the red keyring,
  a pile of post (three leters with a parcle on top), my walet, an umbrela,
  sunglases and the dogs lead.
requests:
  - text: my car keys
    targets: [key-1]
  - text: grab the keys
    targets: [key-1, key-2]
  - text: a letter
    targets: [letter-1, letter-2, letter-3]
  - text: the parcel
    targets: [parcel-1]
  - text: pass me the umberella
    targets: [umbrella-1]
  - text: the dog's lead
    targets: [lead-1]
  - text: my gloves
    targets: []
objects:
  - id: key-1
    category: key
    position: [-0.3, 0.2, 0.01]
    kind: car
  - id: key-2
    category: key
    position: [-0.2, 0.2, 0.01]
    kind: house
    keyring_color: red
  - id: letter-1
    category: letter
    position: [0.0, 0.3, 0.002]
  - id: letter-2
    category: letter
    position: [0.0, 0.3, 0.004]
    rests_on: letter-1
  - id: letter-3
    category: letter
    position: [0.0, 0.3, 0.006]
    rests_on: letter-2
  - id: parcel-1
    category: parcel
    position: [0.0, 0.3, 0.05]
    rests_on: letter-3
  - id: wallet-1
    category: wallet
    position: [0.2, 0.15, 0.01]
  - id: umbrella-1
    category: umbrella
    position: [0.3, 0.45, 0.03]
  - id: sunglasses-1
    category: sunglasses
    position: [-0.15, 0.45, 0.02]
  - id: lead-1
    category: lead
    position: [0.4, 0.2, 0.01]
    kind: dog
