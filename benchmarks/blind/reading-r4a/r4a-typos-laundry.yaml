name: r4a-typos-laundry
batch: "reading-r4a"
style: "typos"
description: >
  On the fodling table theres a pile of towles, three of them, white one on the
  botom and then two blue ones on top. A bottle of detergant with the cap off, a
  box of dryer sheats, one sock with no pair (stripy), a basket with clothes
  pegs in it, and the iorn, unpluged, standing up on it's end.
requests:
  - text: "a blue towel"
    targets: [towel-2, towel-3]
  - text: "the white towel"
    targets: [towel-1]
  - text: "the detergent"
    targets: [bottle-1]
  - text: "that odd sock"
    targets: [sock-1]
  - text: "some pegs"
    targets: [basket-1]
  - text: "the iron"
    targets: [iron-1]
objects:
  - id: towel-1
    category: towel
    position: [-0.3, 0.4, 0.02]
    color: white
  - id: towel-2
    category: towel
    position: [-0.3, 0.4, 0.05]
    rests_on: towel-1
    color: blue
  - id: towel-3
    category: towel
    position: [-0.3, 0.4, 0.08]
    rests_on: towel-2
    color: blue
  - id: bottle-1
    category: bottle
    position: [0.1, 0.6, 0.12]
    contents: detergent
    cap: "off"
  - id: box-1
    category: box
    position: [0.3, 0.6, 0.06]
    contents: dryer sheets
  - id: sock-1
    category: sock
    position: [0.0, 0.2, 0.005]
    pattern: stripy
  - id: basket-1
    category: basket
    position: [0.4, 0.3, 0.05]
    contents: clothes pegs
  - id: iron-1
    category: iron
    position: [-0.05, 0.45, 0.1]
    state: unplugged
