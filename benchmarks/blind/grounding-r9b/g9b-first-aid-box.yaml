name: g9b-first-aid-box
batch: "grounding-r9b"
description: >
  An open first-aid box on a table. Inside the box are a roll of gauze, a box of
  Band-Aids, and an elastic bandage. On the table next to it are a tube of
  Neosporin, a bottle of hydrogen peroxide, a digital thermometer, a pair of
  small scissors, a pack of alcohol wipes, an instant cold pack, and a bottle of
  Benadryl allergy tablets.
requests:
  - text: I sliced my finger chopping onions, it's bleeding a bit
    kind: need
    targets: [box-2, gauze-1]
  - text: something to clean the cut first, not the peroxide
    kind: negation
    targets: [wipes-1]
  - text: I think the kid's running a fever
    kind: need
    targets: [thermometer-1]
  - text: something cold for this swollen ankle
    kind: property
    targets: [pack-1]
  - text: the stretchy one to wrap my wrist
    kind: combined
    targets: [bandage-1]
  - text: Band-Aids or gauze, either one
    kind: alternative
    targets: [box-2, gauze-1]
  - text: is there any aspirin in there
    kind: category
    targets: []
    why: the only pills are Benadryl, an antihistamine
  - text: that tube over there, I'll put some on the scrape
    kind: reference
    targets: [tube-1]
objects:
  - {id: box-1, category: first-aid box, state: open, position: [-0.20, 0.30, 0.06]}
  - {id: gauze-1, category: gauze, in: box-1, position: [-0.25, 0.30, 0.05]}
  - {id: box-2, category: box, brand: band-aid, contents: bandages, in: box-1, position: [-0.18, 0.30, 0.05]}
  - {id: bandage-1, category: elastic bandage, in: box-1, position: [-0.12, 0.30, 0.05]}
  - {id: tube-1, category: ointment, brand: neosporin, position: [0.05, 0.20, 0.02]}
  - {id: bottle-1, category: bottle, contents: hydrogen peroxide, position: [0.15, 0.30, 0.09]}
  - {id: thermometer-1, category: thermometer, kind: digital, position: [0.20, 0.10, 0.01]}
  - {id: scissors-1, category: scissors, size: 1, position: [0.30, 0.15, 0.01]}
  - {id: wipes-1, category: alcohol wipes, position: [0.35, 0.25, 0.01]}
  - {id: pack-1, category: cold pack, kind: instant, position: [-0.30, 0.10, 0.02]}
  - {id: bottle-2, category: pill bottle, brand: benadryl, contents: allergy tablets, position: [0.45, 0.35, 0.05]}
