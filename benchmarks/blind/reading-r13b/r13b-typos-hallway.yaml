name: r13b-typos-hallway
batch: "reading-r13b"
style: "typos"
description: >
  On the hall tabel by the front door: my car keys (the ones with the red
  keyring), a pair of black lether gloves, an umbrela lying along the back, and
  the post, three leters in a pile with a parcle sitting on top of them. Theres
  also a bowl with lose change in it on the rigth.
requests:
  - text: my car keys
    targets: [keys-1]
  - text: one of the letters
    targets: [letter-1, letter-2, letter-3]
  - text: the parcel
    targets: [parcel-1]
  - text: grab the umbrella
    targets: [umbrella-1]
  - text: my gloves
    targets: [gloves-1]
  - text: my wallet
    targets: []
objects:
  - id: keys-1
    category: keys
    position: [-0.30, 0.15, 0.01]
    kind: car
    keyring: red
  - id: gloves-1
    category: gloves
    position: [-0.10, 0.18, 0.01]
    color: black
    material: leather
  - id: umbrella-1
    category: umbrella
    position: [0.00, 0.32, 0.03]
  - id: letter-1
    category: letter
    position: [0.15, 0.18, 0.002]
  - id: letter-2
    category: letter
    position: [0.15, 0.18, 0.004]
    rests_on: letter-1
  - id: letter-3
    category: letter
    position: [0.15, 0.18, 0.006]
    rests_on: letter-2
  - id: parcel-1
    category: parcel
    position: [0.15, 0.18, 0.05]
    rests_on: letter-3
  - id: bowl-1
    category: bowl
    position: [0.40, 0.20, 0.03]
    contents: change
