name: r11b-digits-bakery
batch: "reading-r11b"
style: "digits"
description: >
  Bakery counter at 7am: a dozen brown eggs in an open carton at the back, 1 of them cracked.
  3 croissants on a metal tray in the middle, 2 baguettes side by side in front of the tray.
  A pair of tongs on the left, a couple of paper bags folded flat next to them, and 1 card
  reader at the far right.
requests:
  - text: pass me an egg
    targets: [egg-1, egg-2, egg-3, egg-4, egg-5, egg-6, egg-7, egg-8, egg-9, egg-10, egg-11, egg-12]
  - text: the cracked egg
    targets: [egg-5]
  - text: a croissant please
    targets: [croissant-1, croissant-2, croissant-3]
  - text: the tongs
    targets: [tongs-1]
  - text: one of the paper bags
    targets: [bag-1, bag-2]
  - text: bring me the tray
    targets: [tray-1]
  - text: a muffin
    targets: []
objects:
  - {id: carton-1, category: carton, position: [0.0, 0.575, 0.03], state: open}
  - {id: egg-1, category: egg, position: [-0.125, 0.55, 0.04], in: carton-1, color: brown}
  - {id: egg-2, category: egg, position: [-0.075, 0.55, 0.04], in: carton-1, color: brown}
  - {id: egg-3, category: egg, position: [-0.025, 0.55, 0.04], in: carton-1, color: brown}
  - {id: egg-4, category: egg, position: [0.025, 0.55, 0.04], in: carton-1, color: brown}
  - {id: egg-5, category: egg, position: [0.075, 0.55, 0.04], in: carton-1, color: brown, state: cracked}
  - {id: egg-6, category: egg, position: [0.125, 0.55, 0.04], in: carton-1, color: brown}
  - {id: egg-7, category: egg, position: [-0.125, 0.60, 0.04], in: carton-1, color: brown}
  - {id: egg-8, category: egg, position: [-0.075, 0.60, 0.04], in: carton-1, color: brown}
  - {id: egg-9, category: egg, position: [-0.025, 0.60, 0.04], in: carton-1, color: brown}
  - {id: egg-10, category: egg, position: [0.025, 0.60, 0.04], in: carton-1, color: brown}
  - {id: egg-11, category: egg, position: [0.075, 0.60, 0.04], in: carton-1, color: brown}
  - {id: egg-12, category: egg, position: [0.125, 0.60, 0.04], in: carton-1, color: brown}
  - {id: tray-1, category: tray, position: [0.0, 0.35, 0.01], material: metal}
  - {id: croissant-1, category: croissant, position: [-0.1, 0.35, 0.04], rests_on: tray-1}
  - {id: croissant-2, category: croissant, position: [0.0, 0.35, 0.04], rests_on: tray-1}
  - {id: croissant-3, category: croissant, position: [0.1, 0.35, 0.04], rests_on: tray-1}
  - {id: baguette-1, category: baguette, position: [0.0, 0.16, 0.03]}
  - {id: baguette-2, category: baguette, position: [0.0, 0.1, 0.03]}
  - {id: tongs-1, category: tongs, position: [-0.5, 0.2, 0.015]}
  - {id: bag-1, category: paper bag, position: [-0.35, 0.2, 0.002], state: folded flat}
  - {id: bag-2, category: paper bag, position: [-0.3, 0.25, 0.002], state: folded flat}
  - {id: reader-1, category: card reader, position: [0.65, 0.3, 0.03]}
