name: g9a-first-aid-box
batch: "grounding-r9a"
description: >
  An open first-aid box on the table, with a box of Band-Aid plasters, a roll
  of gauze, a roll of white medical tape, a tube of Savlon antiseptic cream, a
  bottle of hydrogen peroxide, a pair of tweezers, a small pair of scissors, a
  packet of paracetamol, an instant cold pack, and a digital thermometer. The
  box itself is on the table too.
requests:
  - text: I've got a splinter in my thumb
    kind: use
    targets: [tweezers-1]
  - text: a plaster, the Band-Aids
    kind: brand
    targets: [plasters-1]
  - text: something to clean this cut, not the cream
    kind: negation
    targets: [peroxide-1]
  - text: painkillers
    kind: category
    targets: [paracetamol-1]
  - text: I think I twisted my ankle, it's swelling up
    kind: need
    targets: [coldpack-1]
  - text: I'll wrap it, give me the gauze or the tape
    kind: alternative
    targets: [gauze-1, tape-1]
  - text: something cold for this bump on my head
    kind: property
    targets: [coldpack-1]
  - text: the box they're all in
    kind: reference
    targets: [box-1]
objects:
  - {id: box-1, category: first-aid box, state: open, position: [0.00, 0.30, 0.05]}
  - {id: plasters-1, category: plasters, brand: band-aid, in: box-1, position: [-0.10, 0.30, 0.04]}
  - {id: gauze-1, category: gauze, in: box-1, position: [-0.05, 0.32, 0.04]}
  - {id: tape-1, category: medical tape, color: white, in: box-1, position: [0.00, 0.28, 0.04]}
  - {id: cream-1, category: antiseptic cream, brand: savlon, in: box-1, position: [0.05, 0.30, 0.04]}
  - {id: peroxide-1, category: bottle, contents: hydrogen peroxide, position: [0.20, 0.30, 0.08]}
  - {id: tweezers-1, category: tweezers, in: box-1, position: [0.08, 0.25, 0.03]}
  - {id: scissors-1, category: scissors, size: 1, in: box-1, position: [0.10, 0.33, 0.03]}
  - {id: paracetamol-1, category: pill packet, contents: paracetamol, in: box-1, position: [-0.08, 0.26, 0.03]}
  - {id: coldpack-1, category: cold pack, kind: instant, position: [0.30, 0.20, 0.02]}
  - {id: thermometer-1, category: thermometer, kind: digital, position: [-0.25, 0.20, 0.01]}
