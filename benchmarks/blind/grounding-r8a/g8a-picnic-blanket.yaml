name: g8a-picnic-blanket
batch: "grounding-r8a"
description: >
  A picnic blanket with a wicker basket holding two peanut butter sandwiches
  wrapped in foil. Around the basket are a bag of Lay's potato chips, a bag of
  Doritos, a thermos of iced tea, three cans of lime La Croix, a bunch of
  grapes, a bottle of Banana Boat sunscreen, a can of Off! bug spray, and a
  frisbee.
requests:
  - text: I'm getting eaten alive by mosquitoes out here.
    kind: need
    targets: [can-4]
  - text: throw me a La Croix?
    kind: brand
    targets: [can-1, can-2, can-3]
  - text: I'm craving something salty.
    kind: property
    targets: [bag-1, bag-2]
  - text: Is there a sandwich without peanut butter? I'm allergic.
    kind: negation
    targets: []
    why: both sandwiches are peanut butter
  - text: I'd love a sandwich.
    kind: category
    targets: [sandwich-1, sandwich-2]
  - text: Anything we can play catch with?
    kind: use
    targets: [frisbee-1]
  - text: Those grapes, can I have them?
    kind: reference
    targets: [grapes-1]
  - text: a cold drink with a bit of caffeine
    kind: combined
    targets: [thermos-1]
    why: iced tea is cold and has caffeine; La Croix has none
objects:
  - {id: basket-1, category: basket, material: wicker, position: [0.00, 0.50, 0.12]}
  - {id: sandwich-1, category: sandwich, filling: peanut butter, wrapping: foil, in: basket-1, position: [-0.04, 0.50, 0.06]}
  - {id: sandwich-2, category: sandwich, filling: peanut butter, wrapping: foil, in: basket-1, position: [0.04, 0.50, 0.06]}
  - {id: bag-1, category: bag, brand: lay's, contents: potato chips, position: [-0.40, 0.30, 0.05]}
  - {id: bag-2, category: bag, brand: doritos, contents: chips, position: [-0.30, 0.20, 0.05]}
  - {id: thermos-1, category: thermos, contents: iced tea, position: [0.30, 0.55, 0.13]}
  - {id: can-1, category: can, brand: la croix, contents: sparkling water, flavor: lime, position: [0.40, 0.25, 0.06]}
  - {id: can-2, category: can, brand: la croix, contents: sparkling water, flavor: lime, position: [0.46, 0.25, 0.06]}
  - {id: can-3, category: can, brand: la croix, contents: sparkling water, flavor: lime, position: [0.52, 0.25, 0.06]}
  - {id: grapes-1, category: grapes, position: [-0.15, 0.35, 0.03]}
  - {id: bottle-1, category: bottle, brand: banana boat, contents: sunscreen, position: [0.20, 0.15, 0.08]}
  - {id: can-4, category: can, brand: off!, contents: bug spray, position: [0.12, 0.12, 0.09]}
  - {id: frisbee-1, category: frisbee, position: [-0.50, 0.60, 0.01]}
