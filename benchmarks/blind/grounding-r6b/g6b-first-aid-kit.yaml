name: g6b-first-aid-kit
batch: "grounding-r6b"
description: >
  An open first-aid kit sits on the table. Inside it are a box of Band-Aids, a
  roll of gauze, a roll of medical tape, a tube of Neosporin, a bottle of
  Advil, a bottle of Tylenol, a packet of Benadryl tablets, a packet of
  antiseptic wipes, a pair of tweezers, an instant cold pack and an ACE elastic
  bandage.
requests:
  - text: "There's a splinter stuck in my thumb."
    kind: need
    targets: [tweezers-1]
  - text: "Is there any Pepto-Bismol in there?"
    kind: brand
    targets: []
    why: The kit has no Pepto-Bismol or other stomach remedy.
  - text: "A painkiller, but not ibuprofen, it upsets my stomach."
    kind: negation
    targets: [bottle-2]
    why: Advil is ibuprofen; Tylenol is acetaminophen.
  - text: "Anything stretchy in there?"
    kind: property
    targets: [bandage-1]
  - text: "Something to clean the cut before I cover it up."
    kind: use
    targets: [packet-2]
  - text: "A pill for my allergies, not for pain."
    kind: combined
    targets: [packet-1]
  - text: "The stuff I put on the last scrape, the ointment. Where is it?"
    kind: reference
    targets: [tube-1]
  - text: "The gauze or the tape, either will do."
    kind: alternative
    targets: [gauze-1, tape-1]
objects:
  - id: kit-1
    category: first-aid kit
    state: open
    position: [0.00, 0.30, 0.05]
  - id: box-1
    category: box
    brand: band-aid
    contents: bandages
    in: kit-1
    position: [-0.12, 0.32, 0.04]
  - id: gauze-1
    category: gauze roll
    in: kit-1
    position: [-0.08, 0.25, 0.03]
  - id: tape-1
    category: medical tape roll
    in: kit-1
    position: [-0.04, 0.26, 0.03]
  - id: tube-1
    category: tube
    brand: neosporin
    contents: antibiotic ointment
    in: kit-1
    position: [0.00, 0.36, 0.02]
  - id: bottle-1
    category: bottle
    brand: advil
    contents: ibuprofen
    in: kit-1
    position: [0.04, 0.28, 0.05]
  - id: bottle-2
    category: bottle
    brand: tylenol
    contents: acetaminophen
    in: kit-1
    position: [0.08, 0.28, 0.05]
  - id: packet-1
    category: packet
    brand: benadryl
    contents: allergy tablets
    in: kit-1
    position: [0.10, 0.35, 0.02]
  - id: packet-2
    category: packet
    contents: antiseptic wipes
    in: kit-1
    position: [0.13, 0.24, 0.02]
  - id: tweezers-1
    category: tweezers
    in: kit-1
    position: [-0.10, 0.38, 0.02]
  - id: pack-1
    category: cold pack
    kind: instant
    in: kit-1
    position: [0.05, 0.40, 0.03]
  - id: bandage-1
    category: elastic bandage
    brand: ace
    in: kit-1
    position: [-0.02, 0.20, 0.03]
