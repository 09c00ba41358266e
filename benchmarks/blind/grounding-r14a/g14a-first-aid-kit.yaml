name: g14a-first-aid-kit
batch: "grounding-r14a"
description: >
  An open red first-aid kit sits on the table with a box of Band-Aids, a roll
  of gauze, a roll of medical tape and a pair of tweezers inside it. Laid out
  around it are a bottle of hydrogen peroxide, a tube of Neosporin, an instant
  cold pack, a thermometer, a small pair of scissors, a packet of Advil, a pack
  of antiseptic wipes and an ACE elastic bandage.
requests:
  - text: "Ow, I've got a splinter in my thumb."
    kind: need
    targets: [tweezers-1]
  - text: "Is there any Neosporin?"
    kind: brand
    targets: [tube-1]
  - text: "Ice or a cold pack for my ankle, quick"
    kind: alternative
    targets: [pack-1]
  - text: "Something to clean out this cut"
    kind: use
    targets: [bottle-1, wipes-1]
  - text: "Have we got a painkiller in here?"
    kind: category
    targets: [packet-1]
  - text: "A bandage, but not the stretchy wrap"
    kind: negation
    targets: [box-1, gauze-1]
  - text: "Anything that'll get cold?"
    kind: property
    targets: [pack-1]
    why: an instant cold pack goes cold when activated
  - text: "When you're done, pass me the case all that came out of."
    kind: reference
    targets: [kit-1]
objects:
  - id: kit-1
    category: first-aid kit
    color: red
    state: open
    position: [0.00, 0.40, 0.05]
  - id: box-1
    category: box
    brand: band-aid
    contents: adhesive bandages
    position: [-0.06, 0.40, 0.04]
    in: kit-1
  - id: gauze-1
    category: gauze
    position: [-0.02, 0.42, 0.04]
    in: kit-1
  - id: tape-1
    category: medical tape
    position: [0.03, 0.38, 0.03]
    in: kit-1
  - id: tweezers-1
    category: tweezers
    position: [0.07, 0.40, 0.02]
    in: kit-1
  - id: bottle-1
    category: bottle
    contents: hydrogen peroxide
    position: [-0.35, 0.35, 0.10]
  - id: tube-1
    category: tube
    brand: neosporin
    contents: antibiotic ointment
    position: [-0.25, 0.15, 0.01]
  - id: pack-1
    category: cold pack
    kind: instant
    position: [-0.15, 0.10, 0.01]
  - id: thermometer-1
    category: thermometer
    position: [0.15, 0.10, 0.01]
  - id: scissors-1
    category: scissors
    size: 1
    position: [0.25, 0.15, 0.01]
  - id: packet-1
    category: packet
    brand: advil
    contents: ibuprofen
    position: [0.30, 0.30, 0.01]
  - id: wipes-1
    category: wipes
    kind: antiseptic
    position: [0.38, 0.20, 0.01]
  - id: bandage-1
    category: elastic bandage
    brand: ace
    position: [0.40, 0.40, 0.04]
