name: g8b-first-aid-box
batch: "grounding-r8b"
description: >
  An open red first-aid box on a table, holding a box of Band-Aid bandages, a
  roll of gauze, a roll of medical tape, a packet of antiseptic wipes, a tube
  of Neosporin, a pair of tweezers and a pair of medical scissors. Beside it
  are a bottle of Advil, a bottle of Tylenol, a digital thermometer, an
  instant ice pack and a bottle of hydrogen peroxide.
requests:
  - text: "Have we got a painkiller in there?"
    kind: category
    targets: [bottle-1, bottle-2]
  - text: "A painkiller, but not ibuprofen, I'm on blood thinners."
    kind: combined
    targets: [bottle-2]
    why: Advil is ibuprofen; Tylenol is acetaminophen.
  - text: "I've got a splinter in my thumb."
    kind: need
    targets: [tweezers-1]
  - text: "Something to clean out this cut."
    kind: use
    targets: [packet-1, bottle-3]
  - text: "My ankle's swelling up like a balloon."
    kind: need
    targets: [icepack-1]
  - text: "The Band-Aids or the gauze."
    kind: alternative
    targets: [box-2, gauze-1]
  - text: "Could you find the Neosporin?"
    kind: brand
    targets: [tube-1]
  - text: "That red box, I want to check what's missing from it."
    kind: reference
    targets: [box-1]
objects:
  - id: box-1
    category: first-aid box
    color: red
    position: [-0.15, 0.30, 0.06]
  - id: box-2
    category: box
    brand: band-aid
    contents: bandages
    position: [-0.22, 0.30, 0.05]
    in: box-1
  - id: gauze-1
    category: gauze
    position: [-0.17, 0.32, 0.04]
    in: box-1
  - id: tape-1
    category: medical tape
    position: [-0.12, 0.32, 0.04]
    in: box-1
  - id: packet-1
    category: packet
    contents: antiseptic wipes
    position: [-0.08, 0.28, 0.03]
    in: box-1
  - id: tube-1
    category: tube
    brand: neosporin
    contents: antibiotic ointment
    position: [-0.20, 0.25, 0.03]
    in: box-1
  - id: tweezers-1
    category: tweezers
    position: [-0.12, 0.25, 0.02]
    in: box-1
  - id: scissors-1
    category: scissors
    kind: medical
    position: [-0.06, 0.25, 0.02]
    in: box-1
  - id: bottle-1
    category: bottle
    brand: advil
    contents: ibuprofen
    position: [0.15, 0.30, 0.05]
  - id: bottle-2
    category: bottle
    brand: tylenol
    contents: acetaminophen
    position: [0.22, 0.30, 0.05]
  - id: thermometer-1
    category: thermometer
    kind: digital
    position: [0.20, 0.12, 0.01]
  - id: icepack-1
    category: ice pack
    kind: instant
    position: [0.35, 0.20, 0.02]
  - id: bottle-3
    category: bottle
    contents: hydrogen peroxide
    position: [0.40, 0.35, 0.08]
