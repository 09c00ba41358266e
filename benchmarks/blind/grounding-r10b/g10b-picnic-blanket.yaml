name: g10b-picnic-blanket
batch: "grounding-r10b"
description: >
  A picnic blanket with a ham sandwich and a cheese sandwich, a bag of
  salt-and-vinegar Lay's chips, a can of lime La Croix, a can of Dr Pepper, a
  thermos of cold lemonade, a bunch of grapes, a slice of watermelon, a bottle
  of Banana Boat sunscreen, a can of OFF! bug spray, a pack of wet wipes and an
  orange frisbee.
requests:
  - text: "The mosquitoes are eating me alive out here."
    kind: need
    targets: [spray-1]
  - text: "Could you hand me the Dr Pepper?"
    kind: brand
    targets: [can-2]
  - text: "I'm craving something sweet."
    kind: property
    targets: [grapes-1, watermelon-1, can-2, thermos-1]
    why: fruit, Dr Pepper and lemonade are sweet; La Croix is unsweetened and the chips are salty.
  - text: "Something fizzy but with no sugar."
    kind: combined
    targets: [can-1]
    why: both cans are fizzy, but only La Croix is sugar-free.
  - text: "Is there any fruit left?"
    kind: category
    targets: [grapes-1, watermelon-1]
  - text: "Something to get the sticky off the kids' hands."
    kind: use
    targets: [wipes-1]
  - text: "Ham or cheese, I'm not fussy — just a sandwich."
    kind: alternative
    targets: [sandwich-1, sandwich-2]
  - text: "What else is there to eat, apart from the sandwiches?"
    kind: negation
    targets: [bag-1, grapes-1, watermelon-1]
objects:
  - id: sandwich-1
    category: sandwich
    filling: ham
    position: [-0.40, 0.20, 0.03]
  - id: sandwich-2
    category: sandwich
    filling: cheese
    position: [-0.30, 0.22, 0.03]
  - id: bag-1
    category: bag
    contents: chips
    brand: "lay's"
    flavor: salt and vinegar
    position: [-0.10, 0.40, 0.05]
  - id: can-1
    category: can
    brand: la croix
    contents: sparkling water
    flavor: lime
    position: [0.10, 0.30, 0.06]
  - id: can-2
    category: can
    brand: dr pepper
    contents: soda
    position: [0.18, 0.32, 0.06]
  - id: thermos-1
    category: thermos
    contents: lemonade
    state: cold
    position: [0.30, 0.50, 0.13]
  - id: grapes-1
    category: grapes
    position: [0.00, 0.15, 0.03]
  - id: watermelon-1
    category: watermelon
    kind: slice
    position: [0.12, 0.10, 0.03]
  - id: bottle-1
    category: bottle
    brand: banana boat
    contents: sunscreen
    position: [0.45, 0.25, 0.08]
  - id: spray-1
    category: bug spray
    brand: "off!"
    position: [0.52, 0.30, 0.08]
  - id: wipes-1
    category: wet wipes
    position: [0.40, 0.10, 0.02]
  - id: frisbee-1
    category: frisbee
    color: orange
    position: [-0.50, 0.55, 0.01]
