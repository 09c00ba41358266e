name: g13a-first-aid-box
batch: "grounding-r13a"
description: >
  An open first-aid box sits on the table. Inside it are a box of Band-Aids,
  a roll of gauze, a roll of medical tape, a packet of antiseptic wipes, a
  tube of Neosporin, a bottle of Tylenol, a bottle of Advil, a pair of
  tweezers, a small pair of scissors, an instant cold pack, an elastic
  bandage and a tube of hydrocortisone cream.
requests:
  - text: "I've got a splinter stuck in my thumb."
    kind: need
    targets: [tweezers-1]
  - text: "Is there any Tylenol in there?"
    kind: brand
    targets: [bottle-1]
  - text: "Grab me a painkiller."
    kind: category
    targets: [bottle-1, bottle-2]
  - text: "A painkiller that isn't ibuprofen — it wrecks my stomach."
    kind: negation
    targets: [bottle-1]
    why: "Advil is ibuprofen; Tylenol is acetaminophen"
  - text: "Is there anything in the kit that goes cold?"
    kind: property
    targets: [pack-1]
  - text: "Something I can wrap a sprained wrist in."
    kind: use
    targets: [bandage-1]
  - text: "I pulled one of those wipes out earlier — pass me the packet it came from."
    kind: reference
    targets: [packet-1]
  - text: "A cream for these bug bites, and not the antibiotic one."
    kind: combined
    targets: [tube-2]
    why: "hydrocortisone soothes itching; Neosporin is the antibiotic"
objects:
  - id: kit-1
    category: first-aid box
    state: open
    position: [0.0, 0.4, 0.06]
  - id: box-1
    category: box
    brand: band-aid
    contents: bandages
    position: [-0.12, 0.45, 0.04]
    in: kit-1
  - id: gauze-1
    category: gauze
    position: [-0.06, 0.46, 0.03]
    in: kit-1
  - id: tape-1
    category: medical tape
    position: [0.0, 0.46, 0.02]
    in: kit-1
  - id: packet-1
    category: packet
    contents: antiseptic wipes
    position: [0.06, 0.45, 0.02]
    in: kit-1
  - id: tube-1
    category: tube
    brand: neosporin
    contents: antibiotic ointment
    position: [0.12, 0.45, 0.02]
    in: kit-1
  - id: bottle-1
    category: bottle
    brand: tylenol
    contents: acetaminophen
    position: [-0.12, 0.38, 0.04]
    in: kit-1
  - id: bottle-2
    category: bottle
    brand: advil
    contents: ibuprofen
    position: [-0.07, 0.38, 0.04]
    in: kit-1
  - id: tweezers-1
    category: tweezers
    position: [-0.02, 0.36, 0.01]
    in: kit-1
  - id: scissors-1
    category: scissors
    size: small
    position: [0.03, 0.36, 0.01]
    in: kit-1
  - id: pack-1
    category: cold pack
    kind: instant
    position: [0.1, 0.37, 0.02]
    in: kit-1
  - id: bandage-1
    category: elastic bandage
    position: [-0.1, 0.32, 0.03]
    in: kit-1
  - id: tube-2
    category: tube
    contents: hydrocortisone cream
    position: [0.1, 0.32, 0.02]
    in: kit-1
