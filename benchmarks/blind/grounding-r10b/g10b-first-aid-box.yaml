name: g10b-first-aid-box
batch: "grounding-r10b"
description: >
  An open first-aid box with its contents laid out on the table beside it: a
  box of Band-Aids, a roll of gauze, a roll of medical tape, blunt-tipped
  scissors, tweezers, a pack of antiseptic wipes, a tube of Neosporin, a
  bottle of Advil, a brown bottle of hydrogen peroxide, an instant cold pack,
  a thermometer and a pair of latex gloves.
requests:
  - text: "I've got a splinter in my thumb."
    kind: need
    targets: [tweezers-1]
  - text: "Where's the Advil? Hand it over."
    kind: brand
    targets: [bottle-1]
  - text: "Something cold for this bump on my head."
    kind: property
    targets: [pack-1]
    why: the instant cold pack goes cold once it is squeezed.
  - text: "Something to clean out a cut."
    kind: use
    targets: [wipes-1, bottle-2]
    why: antiseptic wipes and hydrogen peroxide both clean wounds.
  - text: "Not those little Band-Aids — I need something for a big gash."
    kind: negation
    targets: [gauze-1]
    why: gauze is what covers a large wound.
  - text: "Get me the tape or the scissors."
    kind: alternative
    targets: [tape-1, scissors-1]
  - text: "Something for the pain that isn't a pill."
    kind: combined
    targets: [pack-1]
    why: Advil is a pill; the cold pack eases pain without one.
  - text: "Gloves, but not latex ones — I'm allergic."
    kind: negation
    targets: []
    why: the only gloves are latex.
objects:
  - id: kit-1
    category: first-aid box
    state: open
    position: [-0.45, 0.50, 0.06]
  - id: bandages-1
    category: box
    brand: "band-aid"
    contents: bandages
    position: [-0.30, 0.20, 0.03]
  - id: gauze-1
    category: gauze
    kind: roll
    position: [-0.15, 0.25, 0.03]
  - id: tape-1
    category: tape
    kind: medical
    position: [-0.05, 0.30, 0.02]
  - id: scissors-1
    category: scissors
    kind: blunt-tipped
    position: [0.10, 0.10, 0.005]
  - id: tweezers-1
    category: tweezers
    position: [0.15, 0.15, 0.003]
  - id: wipes-1
    category: antiseptic wipes
    position: [0.25, 0.20, 0.01]
  - id: tube-1
    category: tube
    brand: neosporin
    contents: antibiotic ointment
    position: [0.30, 0.30, 0.015]
  - id: bottle-1
    category: bottle
    brand: advil
    contents: ibuprofen
    position: [0.40, 0.35, 0.05]
  - id: bottle-2
    category: bottle
    contents: hydrogen peroxide
    color: brown
    position: [0.50, 0.40, 0.09]
  - id: pack-1
    category: cold pack
    kind: instant
    position: [0.00, 0.10, 0.02]
  - id: thermometer-1
    category: thermometer
    position: [0.20, 0.45, 0.005]
  - id: gloves-1
    category: gloves
    material: latex
    position: [-0.20, 0.05, 0.01]
