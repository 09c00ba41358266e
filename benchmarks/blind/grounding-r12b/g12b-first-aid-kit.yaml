name: g12b-first-aid-kit
batch: "grounding-r12b"
description: >
  An open first-aid kit on the kitchen table. Inside it are a roll of gauze, a
  box of Band-Aid bandages, a tube of Neosporin, a bottle of hydrogen peroxide,
  a pair of tweezers, a pair of blunt-tip scissors, an instant cold pack, a
  packet of Tylenol, a packet of Benadryl, a roll of medical tape and a pair of
  latex gloves.
requests:
  - text: I've got a splinter stuck in my palm
    kind: need
    targets: [tweezers-1]
  - text: something to clean out this scrape before I cover it
    kind: use
    targets: [bottle-1]
    why: hydrogen peroxide is the cleaning solution
  - text: anything cold I can hold on this bump?
    kind: property
    targets: [pack-1]
    why: the instant cold pack goes cold once you squeeze it
  - text: can you dig out the Neosporin?
    kind: brand
    targets: [tube-1]
  - text: I need a painkiller, but not Tylenol - it never works on me
    kind: negation
    targets: []
    why: Benadryl is an antihistamine, so Tylenol is the only painkiller
  - text: a Band-Aid or some gauze, whatever's on top
    kind: alternative
    targets: [box-1, gauze-1]
  - text: we're taking that kit on the hike - hand it over
    kind: reference
    targets: [kit-1]
objects:
  - {id: kit-1, category: first aid kit, state: open, position: [0.00, 0.35, 0.05]}
  - {id: gauze-1, category: gauze, in: kit-1, position: [-0.12, 0.38, 0.04]}
  - {id: box-1, category: box, brand: band-aid, contents: bandages, in: kit-1, position: [-0.06, 0.38, 0.04]}
  - {id: tube-1, category: tube, brand: neosporin, contents: antibiotic ointment, in: kit-1, position: [0.00, 0.40, 0.02]}
  - {id: bottle-1, category: bottle, contents: hydrogen peroxide, in: kit-1, position: [0.06, 0.40, 0.06]}
  - {id: tweezers-1, category: tweezers, in: kit-1, position: [0.10, 0.32, 0.02]}
  - {id: scissors-1, category: scissors, type: blunt-tip, in: kit-1, position: [0.12, 0.36, 0.02]}
  - {id: pack-1, category: cold pack, type: instant, in: kit-1, position: [-0.10, 0.32, 0.03]}
  - {id: packet-1, category: packet, brand: tylenol, contents: acetaminophen, in: kit-1, position: [-0.03, 0.31, 0.02]}
  - {id: packet-2, category: packet, brand: benadryl, contents: antihistamine, in: kit-1, position: [0.02, 0.31, 0.02]}
  - {id: tape-1, category: medical tape, in: kit-1, position: [0.06, 0.33, 0.03]}
  - {id: gloves-1, category: latex gloves, in: kit-1, position: [0.14, 0.40, 0.02]}
