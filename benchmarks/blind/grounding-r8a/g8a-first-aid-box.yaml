name: g8a-first-aid-box
batch: "grounding-r8a"
description: >
  An open first-aid box on the table, holding a box of Band-Aid bandages, a
  roll of gauze, a roll of white medical tape, a bottle of hydrogen peroxide, a
  tube of Neosporin, a pair of tweezers, a small pair of scissors, a packet of
  Advil, an instant cold pack, a thermometer, and a packet of alcohol wipes.
  Beside the box sits a bottle of water.
requests:
  - text: Ow. I've got a splinter.
    kind: need
    targets: [tweezers-1]
  - text: Do we have the Neosporin in there?
    kind: brand
    targets: [tube-1]
  - text: I need something to clean this cut out.
    kind: use
    targets: [bottle-1, wipes-1, bottle-2]
    why: peroxide and alcohol wipes clean a cut, and rinsing it with clean water is also fine
  - text: Need something cold for this bump.
    kind: property
    targets: [pack-1]
  - text: some kind of painkiller
    kind: category
    targets: [packet-1]
  - text: Something to cover this scrape. Not a Band-Aid, it's way too big for one.
    kind: negation
    targets: [gauze-1]
  - text: That roll of tape in there, hand it over.
    kind: reference
    targets: [tape-1]
  - text: Advil or Tylenol, whatever we've got.
    kind: alternative
    targets: [packet-1]
    why: there is Advil but no Tylenol
objects:
  - {id: kit-1, category: first-aid box, state: open, position: [0.00, 0.40, 0.06]}
  - {id: box-2, category: box, brand: band-aid, contents: bandages, in: kit-1, position: [-0.12, 0.42, 0.04]}
  - {id: gauze-1, category: gauze, in: kit-1, position: [-0.08, 0.36, 0.04]}
  - {id: tape-1, category: medical tape, color: white, in: kit-1, position: [-0.04, 0.44, 0.03]}
  - {id: bottle-1, category: bottle, contents: hydrogen peroxide, in: kit-1, position: [0.00, 0.46, 0.08]}
  - {id: tube-1, category: tube, brand: neosporin, contents: antibiotic ointment, in: kit-1, position: [0.04, 0.36, 0.02]}
  - {id: tweezers-1, category: tweezers, in: kit-1, position: [0.07, 0.38, 0.02]}
  - {id: scissors-1, category: scissors, size: small, in: kit-1, position: [0.10, 0.42, 0.02]}
  - {id: packet-1, category: packet, brand: advil, contents: ibuprofen, in: kit-1, position: [0.12, 0.36, 0.02]}
  - {id: pack-1, category: cold pack, kind: instant, in: kit-1, position: [-0.10, 0.34, 0.03]}
  - {id: thermometer-1, category: thermometer, in: kit-1, position: [0.14, 0.44, 0.02]}
  - {id: wipes-1, category: alcohol wipes, in: kit-1, position: [0.02, 0.33, 0.02]}
  - {id: bottle-2, category: bottle, contents: water, position: [0.35, 0.30, 0.11]}
