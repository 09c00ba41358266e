name: g10b-garage-bench
batch: "grounding-r10b"
description: >
  A garage workbench with a jug of Castrol motor oil, a red gas can, a Maglite
  flashlight, a pack of Duracell AA batteries, a roll of silver duct tape, a
  bike pump that the user was just using, a pair of rubber gloves, a black can
  of Rust-Oleum spray paint, a socket wrench, an ice scraper and a plastic
  funnel.
requests:
  - text: "Power's gone and I can't see a thing in here."
    kind: need
    targets: [flashlight-1]
  - text: "Can you pass the Duracells?"
    kind: brand
    targets: [batteries-1]
  - text: "Something to get the oil into the engine without spilling it everywhere."
    kind: use
    targets: [funnel-1]
  - text: "Is there anything flammable on the bench? Hand it to me, I'm moving it away from the heater."
    kind: property
    targets: [jug-1, gascan-1, spray-1]
    why: motor oil, gasoline and aerosol spray paint can all burn.
  - text: "Not the duct tape — anything else I could hold this hose together with?"
    kind: negation
    targets: []
    why: apart from the duct tape nothing on the bench can bind a hose.
  - text: "Hand me the pump or the wrench, either'll do."
    kind: alternative
    targets: [pump-1, wrench-1]
  - text: "Give me back what I was just using on the bike."
    kind: reference
    targets: [pump-1]
  - text: "Something small and sharp to snip this cable tie."
    kind: combined
    targets: []
    why: there is no knife, scissors or cutter on the bench.
objects:
  - id: jug-1
    category: jug
    brand: castrol
    contents: motor oil
    position: [-0.50, 0.45, 0.14]
  - id: gascan-1
    category: gas can
    contents: gasoline
    color: red
    position: [-0.35, 0.50, 0.15]
  - id: flashlight-1
    category: flashlight
    brand: maglite
    position: [-0.15, 0.20, 0.03]
  - id: batteries-1
    category: batteries
    brand: duracell
    kind: AA
    position: [-0.05, 0.15, 0.01]
  - id: tape-1
    category: tape
    kind: duct
    color: silver
    position: [0.10, 0.25, 0.03]
  - id: pump-1
    category: bike pump
    position: [0.30, 0.10, 0.03]
  - id: gloves-1
    category: gloves
    material: rubber
    position: [0.20, 0.40, 0.01]
  - id: spray-1
    category: can
    brand: "rust-oleum"
    contents: spray paint
    color: black
    position: [0.45, 0.45, 0.09]
  - id: wrench-1
    category: wrench
    kind: socket
    position: [0.00, 0.35, 0.015]
  - id: scraper-1
    category: ice scraper
    position: [0.50, 0.15, 0.01]
  - id: funnel-1
    category: funnel
    material: plastic
    position: [-0.30, 0.20, 0.05]
